#include "dffd/frozen_block.h"

#include <algorithm>
#include <cmath>

#include "dffd/bezier.h"

namespace handrig {
namespace {

template <class T>
std::pmr::vector<T> exact_copy(const std::vector<T>& from, std::pmr::memory_resource* memory) {
  return std::pmr::vector<T>(from.begin(), from.end(), memory);
}

template <class T>
std::size_t capacity_bytes(const std::pmr::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace

void FrozenBlock::Builder::start(int first, int size) {
  first_ = first;
  size_ = size;
  offsets_.assign(1, 0);
  nodes_.clear();
  u_.clear();
  u_double_.clear();
  binding_.clear();
  kind_.clear();
  shapes_.clear();
  weighted_at_.clear();
}

void FrozenBlock::Builder::append_row(VertexBinding binding, std::span<const NeighborWeight> row, const glm::dvec3& rest,
                                      const RowContext& ctx) {
  binding_.push_back(binding);
  if (binding == VertexBinding::Outside) row = {};
  const std::size_t at = nodes_.size(), n = row.size();
  for (const NeighborWeight& e : row) {
    nodes_.push_back(static_cast<std::uint32_t>(e.id));
    u_.push_back(static_cast<float>(e.u));
    if (ctx.double_rows) u_double_.push_back(e.u);
  }
  offsets_.push_back(static_cast<std::uint32_t>(nodes_.size()));
  if (binding == VertexBinding::Outside) return kind_.push_back(RowKind::Fixed);
  // On a node, or bound to a constraint point: follows it exactly, whatever its weight.
  if (n == 1) return kind_.push_back(RowKind::Single);
  int nweighted = 0, k = -1;
  for (std::size_t e = 0; e < n; ++e)
    if (ctx.weighted[row[e].id]) ++nweighted, k = static_cast<int>(e);
  if (nweighted > 1 || (ctx.degree == 1 && nweighted == 1)) return kind_.push_back(RowKind::Generic);
  kind_.push_back(nweighted == 1 ? RowKind::OneWeighted : RowKind::Plain);
  if (ctx.degree == 1 || ctx.double_rows) return;
  // The sums of row_kernel.h, in double over the coordinates as stored (float).
  double q = 0;
  glm::dvec3 c{};
  for (std::size_t e = 0; e < n; ++e) {
    const double u = u_[at + e];
    q += u * u;
    c += (u * u) * (ctx.nodes[row[e].id] - rest);
  }
  shapes_.push_back({{float(c.x), float(c.y), float(c.z)}, float(q)});
  if (nweighted == 1) weighted_at_.push_back(static_cast<std::uint32_t>(k));
}

void FrozenBlock::Builder::append_copy(const FrozenBlock& src, int local) {
  const std::uint32_t b = src.offsets_[local], e = src.offsets_[local + 1];
  nodes_.insert(nodes_.end(), src.nodes_.begin() + b, src.nodes_.begin() + e);
  u_.insert(u_.end(), src.u_.begin() + b, src.u_.begin() + e);
  if (!src.u_double_.empty()) u_double_.insert(u_double_.end(), src.u_double_.begin() + b, src.u_double_.begin() + e);
  offsets_.push_back(static_cast<std::uint32_t>(nodes_.size()));
  binding_.push_back(src.binding_[local]);
  const RowKind kind = src.kind_[local];
  kind_.push_back(kind);
  if ((kind != RowKind::Plain && kind != RowKind::OneWeighted) || src.shapes_.empty()) return;
  const Cursor c = src.cursor(local);
  shapes_.push_back(src.shapes_[c.shape]);
  if (kind == RowKind::OneWeighted) weighted_at_.push_back(src.weighted_at_[c.weighted]);
}

FrozenBlock FrozenBlock::Builder::build(std::pmr::memory_resource* memory) const {
  if (!memory) memory = std::pmr::new_delete_resource();
  FrozenBlock b(memory);
  b.first_ = first_;
  b.size_ = size_;
  b.offsets_ = exact_copy(offsets_, memory);
  b.nodes_ = exact_copy(nodes_, memory);
  b.u_ = exact_copy(u_, memory);
  b.u_double_ = exact_copy(u_double_, memory);
  b.binding_ = exact_copy(binding_, memory);
  b.kind_ = exact_copy(kind_, memory);
  b.shapes_ = exact_copy(shapes_, memory);
  b.weighted_at_ = exact_copy(weighted_at_, memory);
  for (const RowKind k : kind_) b.generic_rows_ += k == RowKind::Generic;
  return b;
}

void FrozenBlock::row(int local, std::vector<NeighborWeight>& out) const {
  out.resize(row_size(local));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = entry(local, i);
}

FrozenBlock::Cursor FrozenBlock::cursor(int local) const {
  Cursor c;
  for (int r = 0; r < local; ++r) {
    if (kind_[r] == RowKind::Plain) ++c.shape;
    if (kind_[r] == RowKind::OneWeighted) ++c.shape, ++c.weighted;
  }
  return c;
}

std::size_t FrozenBlock::bytes() const {
  return capacity_bytes(offsets_) + capacity_bytes(nodes_) + capacity_bytes(u_) + capacity_bytes(u_double_) +
         capacity_bytes(binding_) + capacity_bytes(kind_) + capacity_bytes(shapes_) + capacity_bytes(weighted_at_);
}

void FrozenBlock::forget_node(int node) {
  const auto above = static_cast<std::uint32_t>(node);
  for (std::uint32_t& id : nodes_)
    if (id > above) --id;
}

glm::dvec3 FrozenBlock::deform_generic(int local, const glm::dvec3& rest, const FramePose& f, const RowContext& ctx,
                                       std::vector<double>& v, std::vector<glm::dvec3>& p, std::vector<double>& a,
                                       std::vector<glm::dvec3>& b) const {
  // Positions relative to the vertex, and the weights' pull as a shift of it: with the weights w_i,
  // v_i = w_i u_i / W, W = sum w_i u_i, the point at rest is x + sum (w_i - 1) u_i (p_i - x) / W
  // (as sum u_i (p_i - x) = 0), exactly x when every weight is 1 whatever the rounding of u.
  const std::size_t n = row_size(local);
  const std::uint32_t* id = nodes_.data() + offsets_[local];
  double total = 0;
  glm::dvec3 pull{};
  v.resize(n), p.resize(n), a.resize(n), b.resize(n);
  for (std::size_t e = 0; e < n; ++e) {
    const NeighborWeight x = entry(local, e);
    const double w = f.weights[x.id];
    v[e] = w * x.u;
    p[e] = ctx.nodes[x.id] - rest;
    pull += ((w - 1.0) * x.u) * p[e];
    total += v[e];
  }
  for (double& x : v) x /= total;
  glm::dvec3 x = rest + pull / total;
  if (ctx.degree == 1) {
    for (std::size_t e = 0; e < n; ++e) x += v[e] * (f.positions[id[e]] - ctx.nodes[id[e]]);
    return x;
  }
  cubic_coefficients(v, p, a, b);
  for (std::size_t e = 0; e < n; ++e)
    x += a[e] * (f.positions[id[e]] - ctx.nodes[id[e]]) + (f.jacobians[id[e]] - glm::dmat3(1.0)) * b[e];
  return x;
}

glm::dvec3 FrozenBlock::deform_row(int local, const glm::dvec3& rest, const FramePose& f, const RowContext& ctx) const {
  switch (kind_[local]) {
    case RowKind::Fixed:
      return rest;
    case RowKind::Single:
      return f.positions[nodes_[offsets_[local]]];
    default: {
      std::vector<double> v, a;
      std::vector<glm::dvec3> p, b;
      return deform_generic(local, rest, f, ctx, v, p, a, b);
    }
  }
}

void FrozenBlock::deform(const FramePose& f, const RowContext& ctx, const glm::dvec3* here, glm::dvec3* to) const {
  std::vector<double> v, a;
  std::vector<glm::dvec3> p, b;
  if (ctx.degree == 3 && !ctx.double_rows && !f.generic) {  // one pass; only rows with several weighted neighbours left
    deform_block(BlockRows{size_, offsets_.data(), kind_.data(), nodes_.data(), u_.data(), shapes_.data(),
                           weighted_at_.data()},
                 FrameNodes{f.frames.data(), f.positions.data(), ctx.nodes.data(), f.weights.data(), ctx.origin}, here, to);
    if (generic_rows_ == 0) return;
    for (int local = 0; local < size_; ++local)
      if (kind_[local] == RowKind::Generic) to[local] = deform_generic(local, here[local], f, ctx, v, p, a, b);
    return;
  }
  for (int local = 0; local < size_; ++local) {
    const std::uint32_t begin = offsets_[local], end = offsets_[local + 1];
    switch (kind_[local]) {
      case RowKind::Fixed:
        to[local] = here[local];
        break;
      case RowKind::Single:
        to[local] = f.positions[nodes_[begin]];
        break;
      case RowKind::Plain:
        if (ctx.degree == 1 && !f.generic) {  // against the displacements, so the rest pose is exact
          glm::dvec3 d{};
          for (std::uint32_t e = begin; e < end; ++e)
            d += (u_double_.empty() ? double(u_[e]) : u_double_[e]) * f.displacements[nodes_[e]];
          to[local] = here[local] + d;
          break;
        }
        [[fallthrough]];
      case RowKind::OneWeighted:
      case RowKind::Generic:
        to[local] = deform_generic(local, here[local], f, ctx, v, p, a, b);
        break;
    }
  }
}

}  // namespace handrig
