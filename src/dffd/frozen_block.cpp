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

}  // namespace

void FrozenBlock::append_row(VertexBinding binding, std::span<const NeighborWeight> row, const RowContext& ctx) {
  const std::size_t base = entries_.size();
  binding_.push_back(binding);
  weighted_.push_back({});
  if (binding == VertexBinding::Outside) row = {};
  for (const auto& e : row) {
    entries_.push_back(e);
    ids_.push_back(e.id);
  }
  offsets_.push_back(static_cast<int>(entries_.size()));
  const std::size_t n = row.size();
  alpha_.resize(base + n, 0.0);
  if (ctx.degree == 3) beta_.resize(base + n, glm::dvec3{});
  if (binding == VertexBinding::Outside) {
    kind_.push_back(Kind::Fixed);
    return;
  }
  int nweighted = 0, k = -1;
  for (std::size_t e = 0; e < n; ++e)
    if (ctx.weighted[row[e].id]) ++nweighted, k = static_cast<int>(e);
  if (n == 1) {  // on a node, or bound to a constraint point: follows it exactly, whatever its weight
    alpha_[base] = 1.0;
    kind_.push_back(Kind::Plain);
    return;
  }
  thread_local std::vector<double> v, a;  // scratch: rows are appended millions of times
  thread_local std::vector<glm::dvec3> p, b;
  v.resize(n), a.resize(n), p.resize(n), b.resize(n);
  for (std::size_t e = 0; e < n; ++e) p[e] = ctx.nodes[row[e].id];
  if (nweighted == 0) {
    kind_.push_back(Kind::Plain);
    if (ctx.degree == 1) {
      for (std::size_t e = 0; e < n; ++e) alpha_[base + e] = row[e].u;
      return;
    }
    for (std::size_t e = 0; e < n; ++e) v[e] = row[e].u;
    cubic_coefficients(v, p, std::span(alpha_).subspan(base, n), std::span(beta_).subspan(base, n));
    return;
  }
  if (nweighted > 1 || ctx.degree == 1) {
    kind_.push_back(Kind::Generic);
    return;
  }
  // One weighted neighbour k: x' (1 + (w - 1) u_k)^3 is a cubic in w; keep it at 4 sample weights.
  kind_.push_back(Kind::OneWeighted);
  Weighted& wt = weighted_.back();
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
}

void FrozenBlock::reserve(std::size_t entries, int degree) {
  offsets_.reserve(size_ + 1);
  binding_.reserve(size_);
  kind_.reserve(size_);
  weighted_.reserve(size_);
  entries_.reserve(entries);
  ids_.reserve(entries);
  alpha_.reserve(entries);
  if (degree == 3) beta_.reserve(entries);
}

void FrozenBlock::append_copy(const FrozenBlock& src, int local) {
  const int b = src.offsets_[local], e = src.offsets_[local + 1];
  entries_.insert(entries_.end(), src.entries_.begin() + b, src.entries_.begin() + e);
  ids_.insert(ids_.end(), src.ids_.begin() + b, src.ids_.begin() + e);
  alpha_.insert(alpha_.end(), src.alpha_.begin() + b, src.alpha_.begin() + e);
  if (!src.beta_.empty()) beta_.insert(beta_.end(), src.beta_.begin() + b, src.beta_.begin() + e);
  offsets_.push_back(static_cast<int>(entries_.size()));
  binding_.push_back(src.binding_[local]);
  kind_.push_back(src.kind_[local]);
  Weighted wt = src.weighted_[local];
  if (src.kind_[local] == Kind::OneWeighted) {
    const int n = e - b;
    const int from = wt.poly;
    wt.poly = static_cast<int>(poly_alpha_.size());
    poly_alpha_.insert(poly_alpha_.end(), src.poly_alpha_.begin() + from, src.poly_alpha_.begin() + from + 4 * n);
    poly_beta_.insert(poly_beta_.end(), src.poly_beta_.begin() + from, src.poly_beta_.begin() + from + 4 * n);
  }
  weighted_.push_back(wt);
}

void FrozenBlock::forget_node(int node) {
  for (std::size_t e = 0; e < entries_.size(); ++e)
    if (entries_[e].id > node) ids_[e] = --entries_[e].id;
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
  std::vector<double> v, a;
  std::vector<glm::dvec3> p, b;
  const glm::dvec3* P = f.positions.data();
  const glm::dmat3* J = f.jacobians.data();
  for (int local = 0; local < size_; ++local) {
    const int vtx = first_ + local;
    const int begin = offsets_[local], end = offsets_[local + 1];
    Kind kind = kind_[local];
    if (f.generic && kind != Kind::Fixed && end - begin > 1) kind = Kind::Generic;
    glm::dvec3 x;
    switch (kind) {
      case Kind::Fixed:
        x = rest[vtx];
        break;
      case Kind::Plain:
        if (ctx.degree == 1 || end - begin == 1) {
          for (int e = begin; e < end; ++e) x += alpha_[e] * P[ids_[e]];
        } else {
          for (int e = begin; e < end; ++e) x += alpha_[e] * P[ids_[e]] + J[ids_[e]] * beta_[e];
        }
        break;
      case Kind::OneWeighted: {
        const Weighted& wt = weighted_[local];
        const double w = f.weights[wt.node];
        double L[4];
        lagrange(w, L);
        for (int e = begin; e < end; ++e) {
          const int q = wt.poly + 4 * (e - begin);
          const double al = L[0] * poly_alpha_[q] + L[1] * poly_alpha_[q + 1] + L[2] * poly_alpha_[q + 2] +
                            L[3] * poly_alpha_[q + 3];
          const glm::dvec3 be = L[0] * poly_beta_[q] + L[1] * poly_beta_[q + 1] + L[2] * poly_beta_[q + 2] +
                          L[3] * poly_beta_[q + 3];
          x += al * P[ids_[e]] + J[ids_[e]] * be;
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
