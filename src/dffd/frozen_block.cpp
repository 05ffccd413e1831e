#include "dffd/frozen_block.h"

#include <algorithm>
#include <cmath>

#include "dffd/bezier.h"

namespace handrig {
namespace {

template <class Real>
RowCoefficient<Real> coefficient(int node, double alpha, const glm::dvec3& beta) {
  return {static_cast<std::uint32_t>(node), {Real(beta.x), Real(beta.y), Real(beta.z), Real(alpha)}};
}

template <class T>
std::pmr::vector<T> exact_copy(const std::vector<T>& from, std::pmr::memory_resource* memory) {
  return std::pmr::vector<T>(from.begin(), from.end(), memory);
}

template <class T>
std::size_t capacity_bytes(const std::pmr::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

// Scratch of the coefficient computations: rows are appended millions of times.
struct Scratch {
  std::vector<double> v, a;
  std::vector<glm::dvec3> p, b;
  std::vector<glm::dvec4> samples;
  void resize(std::size_t n) { v.resize(n), a.resize(n), p.resize(n), b.resize(n); }
};
thread_local Scratch scratch;

}  // namespace

void FrozenBlock::Builder::start(int first, int size) {
  first_ = first;
  size_ = size;
  offsets_.assign(1, 0);
  entries_.clear();
  binding_.clear();
  kind_.clear();
  plain_.clear();
  plain_double_.clear();
  weighted_.clear();
  weighted_double_.clear();
  weighted_rows_.clear();
}

template <class Real>
bool FrozenBlock::Builder::push_weighted(std::span<const NeighborWeight> row, int k, const RowContext& ctx,
                                         std::vector<WeightedCoefficient<Real>>& out) {
  // D^3 (beta, alpha) of each entry at t = w - 1 = 0, 1, 2, 3, then its coefficients in t by
  // forward differences: N(t) = N0 + d1 t + d2 t(t-1)/2 + d3 t(t-1)(t-2)/6.
  const std::size_t n = row.size();
  Scratch& s = scratch;
  s.resize(n);
  for (std::size_t e = 0; e < n; ++e) s.p[e] = ctx.nodes[row[e].id];
  s.samples.resize(4 * n);
  for (int t = 0; t < 4; ++t) {
    const double w = t + 1.0;
    const double D = 1.0 + t * row[k].u;
    for (std::size_t e = 0; e < n; ++e) s.v[e] = (static_cast<int>(e) == k ? w : 1.0) * row[e].u / D;
    cubic_coefficients(s.v, s.p, s.a, s.b);
    const double D3 = D * D * D;
    for (std::size_t e = 0; e < n; ++e) s.samples[4 * e + t] = glm::dvec4(s.b[e] * D3, s.a[e] * D3);
  }
  WeightedRow wrow{static_cast<std::uint32_t>(row[k].id), static_cast<std::uint32_t>(k), row[k].u, {}};
  const std::size_t at = out.size();
  out.resize(at + n);
  double largest = 0, stray = 0;  // the t^2, t^3 terms of entries other than k should vanish
  for (std::size_t e = 0; e < n; ++e) {
    const glm::dvec4* N = &s.samples[4 * e];
    const glm::dvec4 d1 = N[1] - N[0], d2 = N[2] - 2.0 * N[1] + N[0], d3 = N[3] - 3.0 * N[2] + 3.0 * N[1] - N[0];
    const glm::dvec4 c[4] = {N[0], d1 - 0.5 * d2 + d3 / 3.0, 0.5 * (d2 - d3), d3 / 6.0};
    out[at + e].node = static_cast<std::uint32_t>(row[e].id);
    for (int m = 0; m < 2; ++m)
      for (int j = 0; j < 4; ++j) out[at + e].s[m][j] = Real(c[m][j]);
    for (int j = 0; j < 4; ++j) largest = std::max({largest, std::abs(c[0][j]), std::abs(c[1][j])});
    if (static_cast<int>(e) == k) {
      for (int j = 0; j < 4; ++j) wrow.s[0][j] = c[2][j], wrow.s[1][j] = c[3][j];
    } else {
      for (int j = 0; j < 4; ++j) stray = std::max({stray, std::abs(c[2][j]), std::abs(c[3][j])});
    }
  }
  if (stray > 1e-9 * largest) {  // not the structure row_kernel.h relies on: take the general path
    out.resize(at);
    return false;
  }
  weighted_rows_.push_back(wrow);
  return true;
}

void FrozenBlock::Builder::append_row(VertexBinding binding, std::span<const NeighborWeight> row, const RowContext& ctx) {
  binding_.push_back(binding);
  if (binding == VertexBinding::Outside) row = {};
  entries_.insert(entries_.end(), row.begin(), row.end());
  offsets_.push_back(static_cast<std::uint32_t>(entries_.size()));
  const std::size_t n = row.size();
  if (binding == VertexBinding::Outside) return kind_.push_back(RowKind::Fixed);
  // On a node, or bound to a constraint point: follows it exactly, whatever its weight.
  if (n == 1) return kind_.push_back(RowKind::Single);
  int nweighted = 0, k = -1;
  for (std::size_t e = 0; e < n; ++e)
    if (ctx.weighted[row[e].id]) ++nweighted, k = static_cast<int>(e);
  if (ctx.degree == 1) return kind_.push_back(nweighted == 0 ? RowKind::Plain : RowKind::Generic);
  if (nweighted > 1) return kind_.push_back(RowKind::Generic);
  if (nweighted == 1) {
    const bool fits = ctx.double_coefficients ? push_weighted(row, k, ctx, weighted_double_)
                                              : push_weighted(row, k, ctx, weighted_);
    return kind_.push_back(fits ? RowKind::OneWeighted : RowKind::Generic);
  }
  kind_.push_back(RowKind::Plain);
  Scratch& s = scratch;
  s.resize(n);
  for (std::size_t e = 0; e < n; ++e) s.v[e] = row[e].u, s.p[e] = ctx.nodes[row[e].id];
  cubic_coefficients(s.v, s.p, s.a, s.b);
  for (std::size_t e = 0; e < n; ++e) {
    if (ctx.double_coefficients) plain_double_.push_back(coefficient<double>(row[e].id, s.a[e], s.b[e]));
    else plain_.push_back(coefficient<float>(row[e].id, s.a[e], s.b[e]));
  }
}

void FrozenBlock::Builder::append_copy(const FrozenBlock& src, int local) {
  const std::uint32_t b = src.offsets_[local], e = src.offsets_[local + 1], n = e - b;
  entries_.insert(entries_.end(), src.entries_.begin() + b, src.entries_.begin() + e);
  offsets_.push_back(static_cast<std::uint32_t>(entries_.size()));
  binding_.push_back(src.binding_[local]);
  const RowKind kind = src.kind_[local];
  kind_.push_back(kind);
  if (kind != RowKind::Plain && kind != RowKind::OneWeighted) return;
  const Cursor c = src.cursor(local);
  auto copy = [n](const auto& from, std::size_t at, auto& to) {
    if (!from.empty()) to.insert(to.end(), from.begin() + at, from.begin() + at + n);
  };
  if (kind == RowKind::Plain) {
    copy(src.plain_, c.plain, plain_);
    copy(src.plain_double_, c.plain, plain_double_);
  } else {
    copy(src.weighted_, c.weighted, weighted_);
    copy(src.weighted_double_, c.weighted, weighted_double_);
    weighted_rows_.push_back(src.weighted_rows_[c.weighted_row]);
  }
}

FrozenBlock FrozenBlock::Builder::build(std::pmr::memory_resource* memory) const {
  if (!memory) memory = std::pmr::new_delete_resource();
  FrozenBlock b(memory);
  b.first_ = first_;
  b.size_ = size_;
  b.offsets_ = exact_copy(offsets_, memory);
  b.entries_ = exact_copy(entries_, memory);
  b.binding_ = exact_copy(binding_, memory);
  b.kind_ = exact_copy(kind_, memory);
  b.plain_ = exact_copy(plain_, memory);
  b.plain_double_ = exact_copy(plain_double_, memory);
  b.weighted_ = exact_copy(weighted_, memory);
  b.weighted_double_ = exact_copy(weighted_double_, memory);
  b.weighted_rows_ = exact_copy(weighted_rows_, memory);
  for (const RowKind k : kind_) b.generic_rows_ += k == RowKind::Generic;
  return b;
}

FrozenBlock::Cursor FrozenBlock::cursor(int local) const {
  Cursor c;
  for (int r = 0; r < local; ++r) {
    const std::size_t n = offsets_[r + 1] - offsets_[r];
    if (kind_[r] == RowKind::Plain) c.plain += n;
    if (kind_[r] == RowKind::OneWeighted) c.weighted += n, ++c.weighted_row;
  }
  return c;
}

std::size_t FrozenBlock::bytes() const {
  return capacity_bytes(offsets_) + capacity_bytes(entries_) + capacity_bytes(binding_) + capacity_bytes(kind_) +
         capacity_bytes(plain_) + capacity_bytes(plain_double_) + capacity_bytes(weighted_) +
         capacity_bytes(weighted_double_) + capacity_bytes(weighted_rows_);
}

void FrozenBlock::forget_node(int node) {
  const auto above = static_cast<std::uint32_t>(node);
  for (NeighborWeight& e : entries_)
    if (e.id > node) --e.id;
  auto shift = [above](auto& entries) {
    for (auto& c : entries)
      if (c.node > above) --c.node;
  };
  shift(plain_);
  shift(plain_double_);
  shift(weighted_);
  shift(weighted_double_);
  shift(weighted_rows_);
}

glm::dvec3 FrozenBlock::deform_generic(int local, const FramePose& f, const RowContext& ctx, std::vector<double>& v,
                                       std::vector<glm::dvec3>& p, std::vector<double>& a,
                                       std::vector<glm::dvec3>& b) const {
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

void FrozenBlock::deform(const FramePose& f, const RowContext& ctx, const glm::dvec3* here, glm::dvec3* to) const {
  std::vector<double> v, a;
  std::vector<glm::dvec3> p, b;
  if (ctx.degree == 3 && !f.generic) {  // one pass; only rows with several weighted neighbours left
    if (ctx.double_coefficients)
      deform_block(BlockRows<double>{size_, offsets_.data(), kind_.data(), entries_.data(), plain_double_.data(),
                                     weighted_double_.data(), weighted_rows_.data()},
                   FrameNodes<double>{f.motions.data(), f.positions.data(), ctx.nodes.data(), f.weights.data()}, here, to);
    else
      deform_block(BlockRows<float>{size_, offsets_.data(), kind_.data(), entries_.data(), plain_.data(),
                                    weighted_.data(), weighted_rows_.data()},
                   FrameNodes<float>{f.single_motions.data(), f.positions.data(), ctx.nodes.data(), f.weights.data()},
                   here, to);
    if (generic_rows_ == 0) return;
    for (int local = 0; local < size_; ++local)
      if (kind_[local] == RowKind::Generic) to[local] = deform_generic(local, f, ctx, v, p, a, b);
    return;
  }
  for (int local = 0; local < size_; ++local) {
    const std::uint32_t begin = offsets_[local], end = offsets_[local + 1];
    switch (kind_[local]) {
      case RowKind::Fixed:
        to[local] = here[local];
        break;
      case RowKind::Single:
        to[local] = f.positions[entries_[begin].id];
        break;
      case RowKind::Plain:
        if (ctx.degree == 1 && !f.generic) {  // against the displacements, so the rest pose is exact
          double d[3] = {0, 0, 0};
          for (std::uint32_t e = begin; e < end; ++e) {
            const double u = entries_[e].u;
            const auto& m = f.motions[entries_[e].id].row;
            d[0] += u * m[0][3], d[1] += u * m[1][3], d[2] += u * m[2][3];
          }
          to[local] = here[local] + glm::dvec3(d[0], d[1], d[2]);
          break;
        }
        [[fallthrough]];
      case RowKind::OneWeighted:
      case RowKind::Generic:
        to[local] = deform_generic(local, f, ctx, v, p, a, b);
        break;
    }
  }
}

}  // namespace handrig
