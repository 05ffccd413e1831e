#include "dffd/frozen_block.h"

#include "dffd/bezier.h"

namespace handrig {
namespace {

constexpr double kSamples[4] = {1.0, 2.0, 3.0, 4.0};

// Lagrange basis at w over kSamples: the numerator is a cubic in the weight.
void lagrange(double w, double L[4]) {
  for (int s = 0; s < 4; ++s) {
    double l = 1;
    for (int t = 0; t < 4; ++t)
      if (t != s) l *= (w - kSamples[t]) / (kSamples[s] - kSamples[t]);
    L[s] = l;
  }
}

template <class Real>
RowCoefficient<Real> coefficient(int node, double alpha, const glm::dvec3& beta) {
  return {static_cast<std::uint32_t>(node), {Real(beta.x), Real(beta.y), Real(beta.z), Real(alpha)}};
}

}  // namespace

void FrozenBlock::push_coefficients(std::span<const NeighborWeight> row, std::span<const double> alpha,
                                    std::span<const glm::dvec3> beta) {
  for (std::size_t e = 0; e < row.size(); ++e) {
    const double a = alpha.empty() ? 0.0 : alpha[e];
    const glm::dvec3 b = beta.empty() ? glm::dvec3{} : beta[e];
    if (double_.capacity()) double_.push_back(coefficient<double>(row[e].id, a, b));
    else single_.push_back(coefficient<float>(row[e].id, a, b));
  }
}

void FrozenBlock::append_row(VertexBinding binding, std::span<const NeighborWeight> row, const RowContext& ctx) {
  binding_.push_back(binding);
  if (binding == VertexBinding::Outside) row = {};
  entries_.insert(entries_.end(), row.begin(), row.end());
  offsets_.push_back(static_cast<std::uint32_t>(entries_.size()));
  const std::size_t n = row.size();
  const bool cubic = ctx.degree == 3;
  if (binding == VertexBinding::Outside) {
    kind_.push_back(Kind::Fixed);
    return;
  }
  if (n == 1) {  // on a node, or bound to a constraint point: follows it exactly, whatever its weight
    kind_.push_back(Kind::Single);
    if (cubic) push_coefficients(row, {}, {});
    return;
  }
  int nweighted = 0, k = -1;
  for (std::size_t e = 0; e < n; ++e)
    if (ctx.weighted[row[e].id]) ++nweighted, k = static_cast<int>(e);
  if (nweighted == 0 || ctx.degree == 1) {
    kind_.push_back(nweighted == 0 ? Kind::Plain : Kind::Generic);
    if (!cubic) return;  // degree 1 reads the coordinates themselves
  } else if (nweighted > 1) {
    kind_.push_back(Kind::Generic);
    push_coefficients(row, {}, {});
    return;
  }
  thread_local std::vector<double> v, a;  // scratch: rows are appended millions of times
  thread_local std::vector<glm::dvec3> p, b;
  v.resize(n), a.resize(n), p.resize(n), b.resize(n);
  for (std::size_t e = 0; e < n; ++e) p[e] = ctx.nodes[row[e].id];
  if (nweighted == 0) {
    for (std::size_t e = 0; e < n; ++e) v[e] = row[e].u;
    cubic_coefficients(v, p, a, b);
    push_coefficients(row, a, b);
    return;
  }
  // One weighted neighbour k: x' (1 + (w - 1) u_k)^3 is a cubic in w; keep it at 4 sample weights.
  kind_.push_back(Kind::OneWeighted);
  push_coefficients(row, {}, {});
  Weighted wt;
  wt.local = static_cast<int>(binding_.size()) - 1;
  wt.node = row[k].id;
  wt.u = row[k].u;
  wt.poly = static_cast<int>(poly_alpha_.size());
  poly_alpha_.resize(poly_alpha_.size() + 4 * n);
  poly_beta_.resize(poly_beta_.size() + 4 * n);
  for (int s = 0; s < 4; ++s) {
    const double w = kSamples[s];
    const double D = 1.0 + (w - 1.0) * wt.u;
    for (std::size_t e = 0; e < n; ++e) v[e] = (static_cast<int>(e) == k ? w : 1.0) * row[e].u / D;
    cubic_coefficients(v, p, a, b);
    const double D3 = D * D * D;
    for (std::size_t e = 0; e < n; ++e) {
      poly_alpha_[wt.poly + 4 * e + s] = a[e] * D3;
      poly_beta_[wt.poly + 4 * e + s] = b[e] * D3;
    }
  }
  weighted_.push_back(wt);
}

void FrozenBlock::reserve(std::size_t entries, const RowContext& ctx) {
  offsets_.reserve(size_ + 1);
  binding_.reserve(size_);
  kind_.reserve(size_);
  entries_.reserve(entries);
  if (ctx.degree == 3) {
    // A non-zero capacity is also how push_coefficients knows which precision the block keeps.
    if (ctx.double_coefficients) double_.reserve(std::max<std::size_t>(entries, 1));
    else single_.reserve(entries);
  }
}

std::size_t FrozenBlock::bytes() const {
  return offsets_.capacity() * sizeof(std::uint32_t) + entries_.capacity() * sizeof(NeighborWeight) +
         single_.capacity() * sizeof(RowCoefficient<float>) + double_.capacity() * sizeof(RowCoefficient<double>) +
         binding_.capacity() + kind_.capacity() + weighted_.capacity() * sizeof(Weighted) +
         poly_alpha_.capacity() * sizeof(double) + poly_beta_.capacity() * sizeof(glm::dvec3);
}

void FrozenBlock::append_copy(const FrozenBlock& src, int local) {
  const std::uint32_t b = src.offsets_[local], e = src.offsets_[local + 1];
  entries_.insert(entries_.end(), src.entries_.begin() + b, src.entries_.begin() + e);
  if (!src.single_.empty()) single_.insert(single_.end(), src.single_.begin() + b, src.single_.begin() + e);
  if (!src.double_.empty()) double_.insert(double_.end(), src.double_.begin() + b, src.double_.begin() + e);
  offsets_.push_back(static_cast<std::uint32_t>(entries_.size()));
  binding_.push_back(src.binding_[local]);
  kind_.push_back(src.kind_[local]);
  if (src.kind_[local] == Kind::OneWeighted) {
    auto it = std::lower_bound(src.weighted_.begin(), src.weighted_.end(), local,
                               [](const Weighted& w, int l) { return w.local < l; });
    Weighted wt = *it;
    const int n = static_cast<int>(e - b);
    const int from = wt.poly;
    wt.local = static_cast<int>(binding_.size()) - 1;
    wt.poly = static_cast<int>(poly_alpha_.size());
    poly_alpha_.insert(poly_alpha_.end(), src.poly_alpha_.begin() + from, src.poly_alpha_.begin() + from + 4 * n);
    poly_beta_.insert(poly_beta_.end(), src.poly_beta_.begin() + from, src.poly_beta_.begin() + from + 4 * n);
    weighted_.push_back(wt);
  }
}

void FrozenBlock::forget_node(int node) {
  for (NeighborWeight& e : entries_)
    if (e.id > node) --e.id;
  for (auto& c : single_)
    if (c.node > static_cast<std::uint32_t>(node)) --c.node;
  for (auto& c : double_)
    if (c.node > static_cast<std::uint32_t>(node)) --c.node;
  for (Weighted& w : weighted_)
    if (w.node > node) --w.node;
}

glm::dvec3 FrozenBlock::deform_generic(int local, const FramePose& f, const RowContext& ctx, std::vector<double>& v,
                                 std::vector<glm::dvec3>& p, std::vector<double>& a, std::vector<glm::dvec3>& b) const {
  const auto r = row(local);
  const std::size_t n = r.size();
  double total = 0;
  for (const auto& e : r) total += f.weights[e.id] * e.u;
  v.resize(n), p.resize(n), a.resize(n), b.resize(n);
  for (std::size_t e = 0; e < n; ++e) {
    v[e] = f.weights[r[e].id] * r[e].u / total;
    p[e] = ctx.nodes[r[e].id];
  }
  glm::dvec3 x;
  if (ctx.degree == 1) {
    for (std::size_t e = 0; e < n; ++e) x += v[e] * f.positions[r[e].id];
    return x;
  }
  cubic_coefficients(v, p, a, b);
  for (std::size_t e = 0; e < n; ++e) x += a[e] * f.positions[r[e].id] + f.jacobians[r[e].id] * b[e];
  return x;
}

void FrozenBlock::deform(const FramePose& f, const RowContext& ctx, std::span<const glm::dvec3> rest,
                         std::span<glm::dvec3> out) const {
  constexpr auto plain = static_cast<std::uint8_t>(Kind::Plain);
  const auto* kinds = reinterpret_cast<const std::uint8_t*>(kind_.data());
  const bool kernel = ctx.degree == 3 && !f.generic;
  if (kernel) {
    if (!double_.empty())
      deform_plain_rows(size_, offsets_.data(), kinds, plain, double_.data(), f.motions.data(), rest.data() + first_,
                        out.data() + first_);
    else
      deform_plain_rows(size_, offsets_.data(), kinds, plain, single_.data(), f.single_motions.data(), rest.data() + first_,
                        out.data() + first_);
  }
  std::vector<double> v, a;
  std::vector<glm::dvec3> p, b;
  const glm::dvec3* P = f.positions.data();
  const glm::dmat3* J = f.jacobians.data();
  std::size_t next_weighted = 0;
  for (int local = 0; local < size_; ++local) {
    const int vtx = first_ + local;
    const std::uint32_t begin = offsets_[local], end = offsets_[local + 1];
    Kind kind = kind_[local];
    if (kind == Kind::Plain && kernel) continue;
    if (f.generic && (kind == Kind::Plain || kind == Kind::OneWeighted)) kind = Kind::Generic;
    glm::dvec3 x;
    switch (kind) {
      case Kind::Fixed:
        x = rest[vtx];
        break;
      case Kind::Single:
        x = P[entries_[begin].id];
        break;
      case Kind::Plain: {  // degree 1, against the displacements (so the rest pose is exact)
        double d[3] = {0, 0, 0};
        for (std::uint32_t e = begin; e < end; ++e) {
          const double u = entries_[e].u;
          const auto& m = f.motions[entries_[e].id].row;
          d[0] += u * m[0][3], d[1] += u * m[1][3], d[2] += u * m[2][3];
        }
        x = rest[vtx] + glm::dvec3(d[0], d[1], d[2]);
        break;
      }
      case Kind::OneWeighted: {
        while (weighted_[next_weighted].local < local) ++next_weighted;
        const Weighted& wt = weighted_[next_weighted];
        const double w = f.weights[wt.node];
        double L[4];
        lagrange(w, L);
        for (std::uint32_t e = begin; e < end; ++e) {
          const int q = wt.poly + 4 * static_cast<int>(e - begin);
          const double al = L[0] * poly_alpha_[q] + L[1] * poly_alpha_[q + 1] + L[2] * poly_alpha_[q + 2] +
                            L[3] * poly_alpha_[q + 3];
          const glm::dvec3 be = L[0] * poly_beta_[q] + L[1] * poly_beta_[q + 1] + L[2] * poly_beta_[q + 2] +
                          L[3] * poly_beta_[q + 3];
          x += al * P[entries_[e].id] + J[entries_[e].id] * be;
        }
        const double D = 1.0 + (w - 1.0) * wt.u;
        x = x * (1.0 / (D * D * D));
        break;
      }
      case Kind::Generic:
        x = deform_generic(local, f, ctx, v, p, a, b);
        break;
    }
    out[vtx] = x;
  }
}

}  // namespace handrig
