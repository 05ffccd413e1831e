#include "dffd/deformer.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "dffd/bezier.h"
#include "dffd/box3.h"
#include "dffd/delaunay.h"
#include "dffd/error.h"
#include "dffd/finite.h"
#include "dffd/frozen_block.h"
#include "dffd/huge_page_arena.h"
#include "dffd/jacobian_fit.h"
#include "dffd/vertex_index.h"

namespace handrig {
namespace {

std::vector<std::string> node_labels(int cage_count, std::size_t control_count) {
  std::vector<std::string> labels;
  for (int i = 0; i < cage_count; ++i) labels.push_back("cage corner " + std::to_string(i));
  for (std::size_t k = 0; k < control_count; ++k) labels.push_back("control point " + std::to_string(k));
  return labels;
}

std::vector<glm::dvec3> rest_positions(std::span<const ControlPoint> controls) {
  std::vector<glm::dvec3> p;
  for (const ControlPoint& c : controls) p.push_back(c.rest);
  return p;
}

/// Throws InputError for a control set the deformer cannot freeze, in O(controls log controls)
/// whatever the mesh's size (a local edit checks its new control set with it).
void check_control_list(std::span<const ControlPoint> controls, std::size_t vertex_count) {
  check_control_set(controls, vertex_count, "DFFD");
  if (controls.size() < 4)
    throw InputError("DFFD needs at least 4 control points, got " + std::to_string(controls.size()));
  check_triangulable(rest_positions(controls), node_labels(0, controls.size()));
  // Two points on one vertex: the first control point (in order) whose vertex an earlier one took.
  std::vector<std::pair<int, int>> bound;  // vertex, control
  for (std::size_t k = 0; k < controls.size(); ++k)
    if (controls[k].vertex) bound.emplace_back(*controls[k].vertex, static_cast<int>(k));
  std::sort(bound.begin(), bound.end());
  // Within a vertex's run the controls ascend, so the smallest later one is a run's second, and
  // the entry before it is that run's first.
  std::optional<std::pair<int, int>> clash;  // (earlier, later), the later one smallest
  for (std::size_t i = 1; i < bound.size(); ++i)
    if (bound[i].first == bound[i - 1].first && (!clash || bound[i].second < clash->second))
      clash = std::pair{bound[i - 1].second, bound[i].second};
  if (clash)
    throw InputError("control points " + std::to_string(clash->first) + " and " + std::to_string(clash->second) +
                     " are both bound to vertex " + std::to_string(*controls[clash->second].vertex));
}

/// check_control_list, then, per mesh vertex, the constraint point bound to it or -1.
std::vector<int> check_controls(std::span<const ControlPoint> controls, std::size_t vertex_count) {
  check_control_list(controls, vertex_count);
  std::vector<int> owners(vertex_count, -1);
  for (std::size_t k = 0; k < controls.size(); ++k)
    if (controls[k].vertex) owners[*controls[k].vertex] = static_cast<int>(k);
  return owners;
}

// 21 bits of x, y and z interleaved: consecutive codes are near in space.
std::uint64_t morton(const glm::dvec3& p, const Box3& box) {
  std::uint64_t code = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = box.hi[axis] - box.lo[axis];
    const double t = extent > 0 ? (p[axis] - box.lo[axis]) / extent : 0.0;
    const auto q = static_cast<std::uint64_t>(std::clamp(t, 0.0, 1.0) * 2097151.0);
    for (int bit = 0; bit < 21; ++bit) code |= ((q >> bit) & 1u) << (3 * bit + axis);
  }
  return code;
}

/// The mesh's rest vertices in the order the rows keep them: a Morton order, so that the vertices
/// of a block (and of an edit's region) are near one another in space. A vertex's place in it is
/// its slot. Shared between a deformer's successive freezes.
struct VertexOrder {
  std::vector<glm::dvec3> rest;  // by slot
  std::vector<int> vertex;       // slot -> mesh vertex
  std::vector<int> slot;         // mesh vertex -> slot
  Box3 box;

  explicit VertexOrder(std::span<const glm::dvec3> vertices) {
    const std::size_t n = vertices.size();
    for (const glm::dvec3& v : vertices) box.extend(v);
    std::vector<std::pair<std::uint64_t, int>> keys(n);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t v) { keys[v] = {morton(vertices[v], box), static_cast<int>(v)}; });
    tbb::parallel_sort(keys.begin(), keys.end());
    rest.resize(n), vertex.resize(n), slot.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      vertex[k] = keys[k].second;
      slot[keys[k].second] = static_cast<int>(k);
      rest[k] = vertices[keys[k].second];
    }
  }
  std::size_t bytes() const {
    return rest.capacity() * sizeof(glm::dvec3) + (vertex.capacity() + slot.capacity()) * sizeof(int);
  }
};

}  // namespace

/// Everything a freeze produces. Built whole into a new object and swapped in, so a failed
/// (re)freeze leaves the deformer as it was.
struct Deformer::Impl {
  std::shared_ptr<const VertexOrder> order;
  Box3 box;                // the box the cage was made from
  std::unique_ptr<Delaunay> dt;
  std::shared_ptr<const VertexIndex> index;  // built at the first local edit, over the slots
  std::unique_ptr<HugePageArena> arena_memory;  // the full freeze's rows; before `blocks`, outlives them
  std::vector<FrozenBlock> blocks;  // by slot
  std::vector<int> constraint_of_vertex;  // control index or -1
  RowContext ctx;                         // node rest positions, weighted flags, degree
  std::shared_ptr<tbb::task_arena> arena;

  template <class F>
  void run(F&& f) {
    arena->execute(std::forward<F>(f));
  }

  const TetMesh& tets() const { return dt->tets(); }

  // Recomputes the rows of `vertices` (mesh vertices, sorted) and rebuilds the blocks that hold them.
  // `memory`: where the new blocks live (the full freeze's arena, or the heap for local edits).
  // With `given`, the rows of `vertices` are taken from it (same vertices) instead of computed.
  void refreeze(const std::vector<int>& vertices, int cage_count, std::pmr::memory_resource* memory = nullptr,
                const SavedRows* given = nullptr) {
    std::vector<std::pair<int, int>> slots(vertices.size());  // slot, index in vertices
    for (std::size_t k = 0; k < vertices.size(); ++k) slots[k] = {order->slot[vertices[k]], static_cast<int>(k)};
    if (!std::is_sorted(slots.begin(), slots.end())) tbb::parallel_sort(slots.begin(), slots.end());
    refreeze_slots(slots, cage_count, memory, given);
  }

  void refreeze_slots(const std::vector<std::pair<int, int>>& slots, int cage_count, std::pmr::memory_resource* memory,
                      const SavedRows* given) {
    std::vector<std::pair<std::size_t, std::size_t>> ranges;  // per touched block: [begin, end) in slots
    for (std::size_t i = 0; i < slots.size();) {
      const std::size_t b = slots[i].first / kBlockSize;
      std::size_t j = i;
      while (j < slots.size() && slots[j].first / kBlockSize == b) ++j;
      ranges.emplace_back(i, j);
      i = j;
    }
    tbb::enumerable_thread_specific<std::unique_ptr<SibsonQuery>> queries;
    const TetMesh& t = tets();
    run([&] {
      tbb::parallel_for(std::size_t(0), ranges.size(), [&](std::size_t r) {
        auto& q = queries.local();
        if (!q) q = std::make_unique<SibsonQuery>(t);
        const auto [begin, end] = ranges[r];
        const std::size_t b = slots[begin].first / kBlockSize;
        thread_local FrozenBlock::Builder next;  // scratch: the block is copied out at its exact size
        thread_local std::vector<NeighborWeight> row;
        next.start(blocks[b].first(), blocks[b].size());
        std::size_t k = begin;
        for (int local = 0; local < blocks[b].size(); ++local) {
          if (k < end && slots[k].first == blocks[b].first() + local) {
            VertexBinding binding;
            if (given) {
              binding = given->bindings[slots[k].second];
              row.assign(given->row(slots[k].second).begin(), given->row(slots[k].second).end());
            } else {
              binding = compute_row(*q, slots[k].first, cage_count, row);
            }
            next.append_row(binding, row, order->rest[slots[k].first], ctx);
            ++k;
          } else {
            next.append_copy(blocks[b], local);
          }
        }
        FrozenBlock built = next.build(memory);
        std::destroy_at(&blocks[b]);  // not move-assignment: that would copy into the old block's memory
        std::construct_at(&blocks[b], std::move(built));
      });
    });
  }

  VertexBinding compute_row(SibsonQuery& q, int slot, int cage_count, std::vector<NeighborWeight>& row) const {
    if (const int c = constraint_of_vertex[order->vertex[slot]]; c >= 0) {
      row.assign(1, {cage_count + c, 1.0});
      return VertexBinding::Constraint;
    }
    return q.compute(order->rest[slot], row) == SibsonStatus::Outside ? VertexBinding::Outside : VertexBinding::Free;
  }

  void set_context(std::span<const ControlPoint> controls, int cage_count, const DffdOptions& options) {
    ctx.degree = options.degree;
    ctx.double_rows = options.double_coefficients;
    ctx.origin = 0.5 * (order->box.lo + order->box.hi);
    ctx.nodes = tets().points;
    ctx.weighted.assign(ctx.nodes.size(), 0);
    for (std::size_t k = 0; k < controls.size(); ++k)
      ctx.weighted[cage_count + k] = controls[k].kind == PointKind::Inflation || controls[k].weight != 1.0;
  }
};

Deformer::Deformer(std::span<const glm::dvec3> rest_vertices, std::vector<ControlPoint> controls, DffdOptions options)
    : controls_(std::move(controls)), options_(options) {
  if (options_.degree != 1 && options_.degree != 3)
    throw InputError("DFFD degree must be 1 or 3, got " + std::to_string(options_.degree));
  if (rest_vertices.empty()) throw InputError("the mesh has no vertices");
  for (std::size_t v = 0; v < rest_vertices.size(); ++v)
    if (!is_finite(rest_vertices[v])) throw InputError("mesh vertex " + std::to_string(v) + " is not finite");
  if (options_.cage.enabled && !(std::isfinite(options_.cage.scale) && options_.cage.scale > 1.0))
    throw InputError("cage scale must be a finite number > 1");
  auto impl = std::make_unique<Impl>();
  const int automatic = tbb::task_arena::automatic;  // a copy: the constant has no definition to bind to
  impl->arena = std::make_shared<tbb::task_arena>(options_.threads > 0 ? options_.threads : automatic);
  impl->run([&] { impl->order = std::make_shared<const VertexOrder>(rest_vertices); });
  impl_ = std::move(impl);
  full_freeze(controls_);
}

Deformer::~Deformer() = default;
Deformer::Deformer(Deformer&&) noexcept = default;
Deformer& Deformer::operator=(Deformer&&) noexcept = default;

void Deformer::full_freeze(const std::vector<ControlPoint>& controls) {
  std::vector<int> owners = check_controls(controls, impl_->order->rest.size());
  const std::vector<glm::dvec3> control_rest = rest_positions(controls);
  auto impl = std::make_unique<Impl>();
  impl->order = impl_->order;
  impl->index = impl_->index;
  impl->arena = impl_->arena;
  impl->constraint_of_vertex = std::move(owners);
  impl->box = rig_box(impl->order->box, controls);
  std::vector<glm::dvec3> nodes = cage_corners(options_.cage, impl->box);
  const int cage_count = static_cast<int>(nodes.size());
  nodes.insert(nodes.end(), control_rest.begin(), control_rest.end());
  // Inside the arena, so that the triangulation's parallel parts keep to options_.threads too.
  impl->run([&] { impl->dt = std::make_unique<Delaunay>(nodes, node_labels(cage_count, controls.size())); });
  impl->set_context(controls, cage_count, options_);
  const std::size_t n = impl->order->rest.size();
  impl->blocks.reserve((n + kBlockSize - 1) / kBlockSize);
  for (std::size_t first = 0; first < n; first += kBlockSize)
    impl->blocks.emplace_back(static_cast<int>(first), static_cast<int>(std::min(kBlockSize, n - first)));
  std::vector<std::pair<int, int>> all(n);
  for (std::size_t v = 0; v < n; ++v) all[v] = {static_cast<int>(v), 0};
  impl->arena_memory = std::make_unique<HugePageArena>();
  impl->refreeze_slots(all, cage_count, impl->arena_memory.get(), nullptr);
  impl_ = std::move(impl);
  cage_count_ = cage_count;
}

std::size_t Deformer::vertex_count() const { return impl_->order->rest.size(); }

std::size_t Deformer::frozen_bytes() const {
  std::size_t bytes = impl_->order->bytes() + impl_->constraint_of_vertex.capacity() * sizeof(int) +
                      impl_->blocks.capacity() * sizeof(FrozenBlock);
  for (const FrozenBlock& b : impl_->blocks) bytes += b.bytes();
  return bytes;
}
std::span<const glm::dvec3> Deformer::nodes() const { return impl_->tets().points; }
const glm::dvec3& Deformer::rest_vertex(int v) const { return impl_->order->rest[impl_->order->slot.at(v)]; }
bool Deformer::weighted_node(int node) const { return impl_->ctx.weighted.at(node) != 0; }
glm::dvec3 Deformer::origin() const { return impl_->ctx.origin; }
void Deformer::run_in_arena(const std::function<void()>& f) const { impl_->run(f); }

std::vector<NeighborWeight> Deformer::row(int v) const {
  const int slot = impl_->order->slot.at(v);
  std::vector<NeighborWeight> out;
  impl_->blocks[slot / kBlockSize].row(slot % kBlockSize, out);
  return out;
}

VertexBinding Deformer::binding(int v) const {
  const int slot = impl_->order->slot.at(v);
  return impl_->blocks[slot / kBlockSize].binding(slot % kBlockSize);
}

std::vector<glm::dmat3> Deformer::estimate_jacobians(std::span<const glm::dvec3> deformed) const {
  if (deformed.size() != controls_.size())
    throw InputError("expected " + std::to_string(controls_.size()) + " deformed control points, got " +
                     std::to_string(deformed.size()));
  std::vector<glm::dmat3> out(controls_.size());
  std::vector<glm::dvec3> rest_nb, def_nb;
  for (std::size_t k = 0; k < controls_.size(); ++k) {
    rest_nb.clear();
    def_nb.clear();
    for (int node : impl_->dt->neighbors_of(node_of_control(static_cast<int>(k)))) {
      if (node < cage_count_) continue;
      rest_nb.push_back(controls_[node - cage_count_].rest);
      def_nb.push_back(deformed[node - cage_count_]);
    }
    out[k] = fit_jacobian(controls_[k].rest, deformed[k], rest_nb, def_nb);
  }
  return out;
}

FramePose Deformer::frame_pose(const ControlPose& pose) const {
  const std::size_t n = controls_.size();
  if (pose.positions.size() != n)
    throw InputError("expected " + std::to_string(n) + " deformed control points, got " +
                     std::to_string(pose.positions.size()));
  if (!pose.jacobians.empty() && pose.jacobians.size() != n)
    throw InputError("expected " + std::to_string(n) + " Jacobians, got " + std::to_string(pose.jacobians.size()));
  if (!pose.weights.empty() && pose.weights.size() != n)
    throw InputError("expected " + std::to_string(n) + " weights, got " + std::to_string(pose.weights.size()));
  FramePose f;
  const auto nodes = this->nodes();
  f.positions.assign(nodes.begin(), nodes.end());
  f.jacobians.assign(nodes.size(), glm::dmat3(1.0));
  f.weights.assign(nodes.size(), 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    f.positions[cage_count_ + k] = pose.positions[k];
    f.weights[cage_count_ + k] = pose.weights.empty() ? controls_[k].weight : pose.weights[k];
    if (!is_finite(pose.positions[k])) throw InputError("deformed control point " + std::to_string(k) + " is not finite");
    if (!(std::isfinite(f.weights[cage_count_ + k]) && f.weights[cage_count_ + k] > 0))
      throw InputError("weight of control point " + std::to_string(k) + " must be a finite number > 0");
  }
  if (options_.degree == 3) {
    bool missing = pose.jacobians.empty();
    for (const auto& j : pose.jacobians) missing = missing || !j;
    std::vector<glm::dmat3> estimated;
    if (missing) estimated = estimate_jacobians(pose.positions);
    for (std::size_t k = 0; k < n; ++k)
      f.jacobians[cage_count_ + k] = (!pose.jacobians.empty() && pose.jacobians[k]) ? *pose.jacobians[k] : estimated[k];
  }
  for (std::size_t i = 0; i < f.weights.size(); ++i)
    if (f.weights[i] != 1.0 && !impl_->ctx.weighted[i]) f.generic = true;
  if (options_.degree == 1) {
    f.displacements.resize(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) f.displacements[i] = f.positions[i] - nodes[i];
  } else if (!options_.double_coefficients) {
    f.frames.resize(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
      f.frames[i] = node_frame(nodes[i], f.positions[i], f.jacobians[i], impl_->ctx.origin);
  }
  return f;
}

void Deformer::deform(const ControlPose& pose, std::span<glm::dvec3> out) const {
  if (out.size() != vertex_count())
    throw InputError("output has " + std::to_string(out.size()) + " vertices, the mesh " +
                     std::to_string(vertex_count()));
  const FramePose f = frame_pose(pose);
  const Impl& impl = *impl_;
  impl_->run([&] {
    tbb::parallel_for(std::size_t(0), impl.blocks.size(), [&](std::size_t b) {
      const FrozenBlock& block = impl.blocks[b];
      glm::dvec3 here[kBlockSize];
      block.deform(f, impl.ctx, impl.order->rest.data() + block.first(), here);
      const int* vertex = impl.order->vertex.data() + block.first();
      for (int r = 0; r < block.size(); ++r) out[vertex[r]] = here[r];
    });
  });
}

void Deformer::deform_vertices(const ControlPose& pose, std::span<const int> vertices, std::span<glm::dvec3> out) const {
  if (out.size() != vertex_count())
    throw InputError("output has " + std::to_string(out.size()) + " vertices, the mesh " +
                     std::to_string(vertex_count()));
  if (vertices.empty()) return;
  const FramePose f = frame_pose(pose);
  for (const int v : vertices) {
    const int slot = impl_->order->slot.at(v);
    const FrozenBlock& block = impl_->blocks[slot / kBlockSize];
    out[v] = block.deform_row(slot % kBlockSize, impl_->order->rest[slot], f, impl_->ctx);
  }
}

std::vector<glm::dvec3> Deformer::deform(const ControlPose& pose) const {
  std::vector<glm::dvec3> out(vertex_count());
  deform(pose, out);
  return out;
}

std::vector<glm::dvec3> Deformer::deform_reference(const ControlPose& pose) const {
  const FramePose f = frame_pose(pose);
  std::vector<glm::dvec3> out(vertex_count());
  std::vector<double> v;
  std::vector<glm::dvec3> p, q;
  std::vector<glm::dmat3> J;
  for (std::size_t x = 0; x < out.size(); ++x) {
    const auto r = row(static_cast<int>(x));
    if (binding(static_cast<int>(x)) == VertexBinding::Outside) {
      out[x] = impl_->order->rest[impl_->order->slot[x]];
      continue;
    }
    v.clear(), p.clear(), q.clear(), J.clear();
    double total = 0;
    for (const auto& e : r) total += f.weights[e.id] * e.u;
    for (const auto& e : r) {
      v.push_back(f.weights[e.id] * e.u / total);
      p.push_back(impl_->ctx.nodes[e.id]);
      q.push_back(f.positions[e.id]);
      J.push_back(f.jacobians[e.id]);
    }
    if (options_.degree == 1) {
      glm::dvec3 s;
      for (std::size_t i = 0; i < v.size(); ++i) s += v[i] * q[i];
      out[x] = s;
    } else {
      out[x] = cubic_bezier_reference(v, p, q, J);
    }
  }
  return out;
}

std::vector<Influence> Deformer::region_of_influence(int k) const {
  if (k < 0 || static_cast<std::size_t>(k) >= controls_.size())
    throw InputError("control point " + std::to_string(k) + " does not exist");
  const int node = node_of_control(k);
  std::vector<Influence> out;
  for (const FrozenBlock& b : impl_->blocks)
    for (int local = 0; local < b.size(); ++local)
      for (std::size_t i = 0; i < b.row_size(local); ++i)
        if (const NeighborWeight e = b.entry(local, i); e.id == node)
          out.push_back({impl_->order->vertex[b.first() + local], e.u});
  std::sort(out.begin(), out.end(), [](const Influence& a, const Influence& b) { return a.vertex < b.vertex; });
  return out;
}

EditStats Deformer::apply_edit(std::vector<ControlPoint> next, const std::function<Change(Delaunay&)>& edit,
                               std::vector<int> extra_vertices, int removed_node) {
  check_control_list(next, vertex_count());
  EditStats stats;
  if (!moves_cage(next)) {
    Change change;  // the edit throws (changing nothing) if the point collides
    impl_->run([&] { change = edit(*impl_->dt); });
    if (!change.global) {
      if (!impl_->index) impl_->index = std::make_shared<VertexIndex>(impl_->order->rest);
      // The spheres overlap: keep each slot once (a bitmap), in slot order.
      std::vector<int> found;
      for (const Sphere& s : change.spheres) impl_->index->in_ball(s.center, s.squared_radius, found);
      for (const int v : extra_vertices) found.push_back(impl_->order->slot[v]);
      std::vector<std::uint64_t> seen((vertex_count() + 63) / 64, 0);
      for (const int slot : found) seen[slot >> 6] |= std::uint64_t(1) << (slot & 63);
      std::vector<int> vertices;
      std::vector<std::pair<int, int>> slots;  // slot, 0 (no given rows)
      for (std::size_t word = 0; word < seen.size(); ++word)
        for (std::uint64_t bits = seen[word]; bits; bits &= bits - 1)
          slots.push_back({static_cast<int>(64 * word + std::countr_zero(bits)), 0});
      for (const auto& [slot, index] : slots) vertices.push_back(impl_->order->vertex[slot]);
      std::sort(vertices.begin(), vertices.end());
      stats.previous = saved_rows(vertices);  // before forget_node renumbers them
      if (removed_node >= 0)  // every row's node ids above it shift: on all cores
        impl_->run([&] {
          tbb::parallel_for(std::size_t(0), impl_->blocks.size(), [&](std::size_t b) { impl_->blocks[b].forget_node(removed_node); });
        });
      for (const ControlPoint& c : controls_)  // the bound vertices only, not a vertex-sized array
        if (c.vertex) impl_->constraint_of_vertex[*c.vertex] = -1;
      for (std::size_t k = 0; k < next.size(); ++k)
        if (next[k].vertex) impl_->constraint_of_vertex[*next[k].vertex] = static_cast<int>(k);
      controls_ = std::move(next);
      impl_->set_context(controls_, cage_count_, options_);
      impl_->refreeze_slots(slots, cage_count_, nullptr, nullptr);
      stats.recomputed = vertices.size();
      return stats;
    }
  }
  full_freeze(next);
  controls_ = std::move(next);
  stats.full = true;
  stats.recomputed = vertex_count();
  return stats;
}

EditStats Deformer::insert_control_point(const ControlPoint& point) {
  std::vector<ControlPoint> next = controls_;
  next.push_back(point);
  std::vector<int> extra;
  if (point.vertex) extra.push_back(*point.vertex);
  return apply_edit(std::move(next), [&](Delaunay& dt) { return dt.insert(point.rest); }, std::move(extra), -1);
}

EditStats Deformer::remove_control_point(int k) {
  if (k < 0 || static_cast<std::size_t>(k) >= controls_.size())
    throw InputError("control point " + std::to_string(k) + " does not exist");
  std::vector<ControlPoint> next = controls_;
  std::vector<int> extra;
  if (next[k].vertex) extra.push_back(*next[k].vertex);
  next.erase(next.begin() + k);
  const int node = node_of_control(k);
  return apply_edit(std::move(next), [&](Delaunay& dt) { return dt.remove(node); }, std::move(extra), node);
}

EditStats Deformer::move_control_point(int k, const glm::dvec3& rest) {
  if (k < 0 || static_cast<std::size_t>(k) >= controls_.size())
    throw InputError("control point " + std::to_string(k) + " does not exist");
  std::vector<ControlPoint> next = controls_;
  next[k].rest = rest;
  const int node = node_of_control(k);
  return apply_edit(std::move(next), [&](Delaunay& dt) { return dt.move(node, rest); }, {}, -1);
}

EditStats Deformer::set_control_point_weight(int k, PointKind kind, double weight) {
  if (k < 0 || static_cast<std::size_t>(k) >= controls_.size())
    throw InputError("control point " + std::to_string(k) + " does not exist");
  if (!(std::isfinite(weight) && weight > 0)) throw InputError("weight must be a finite number > 0");
  if (kind == PointKind::Constraint && !controls_[k].vertex)
    throw InputError("control point " + std::to_string(k) + " has no vertex to be a constraint point on");
  const int node = node_of_control(k);
  const bool was_weighted = impl_->ctx.weighted[node];
  controls_[k].kind = kind;
  controls_[k].weight = weight;
  std::vector<int> vertices;
  if (kind != PointKind::Constraint && controls_[k].vertex) {
    // No longer a constraint: its vertex gets natural-neighbour coordinates again.
    vertices.push_back(*controls_[k].vertex);
    impl_->constraint_of_vertex[*controls_[k].vertex] = -1;
    controls_[k].vertex.reset();
  }
  impl_->set_context(controls_, cage_count_, options_);
  // Rows holding the point were built for its old weighted flag: rebuild them for the new one.
  if (static_cast<bool>(impl_->ctx.weighted[node]) != was_weighted)
    for (const Influence& i : region_of_influence(k)) vertices.push_back(i.vertex);
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  EditStats stats;
  if (vertices.empty()) return stats;
  stats.previous = saved_rows(vertices);
  impl_->refreeze(vertices, cage_count_);
  stats.recomputed = vertices.size();
  return stats;
}

SavedRows rows_without(const SavedRows& rows, const std::vector<int>& skip) {
  SavedRows kept;
  for (std::size_t k = 0; k < rows.vertices.size(); ++k) {
    if (std::binary_search(skip.begin(), skip.end(), rows.vertices[k])) continue;
    kept.vertices.push_back(rows.vertices[k]);
    kept.bindings.push_back(rows.bindings[k]);
    const auto r = rows.row(k);
    kept.entries.insert(kept.entries.end(), r.begin(), r.end());
    kept.ends.push_back(kept.entries.size());
  }
  return kept;
}

bool Deformer::moves_cage(std::span<const ControlPoint> controls) const {
  return options_.cage.enabled && !(rig_box(impl_->order->box, controls) == impl_->box);
}

SavedRows Deformer::saved_rows(std::span<const int> vertices) const {
  SavedRows saved;
  saved.vertices.assign(vertices.begin(), vertices.end());
  const std::size_t n = vertices.size();
  // Read block by block (in slot order), written in vertex order.
  std::vector<std::pair<int, int>> by_slot(n);  // slot, index in vertices
  for (std::size_t k = 0; k < n; ++k) {
    const int v = vertices[k];
    if (v < 0 || static_cast<std::size_t>(v) >= vertex_count() || (k > 0 && v <= vertices[k - 1]))
      throw std::invalid_argument("Deformer::saved_rows: vertices must be sorted, unique and < " + std::to_string(vertex_count()));
    by_slot[k] = {impl_->order->slot[v], static_cast<int>(k)};
  }
  std::sort(by_slot.begin(), by_slot.end());
  saved.bindings.resize(n);
  saved.ends.resize(n);
  for (const auto& [slot, k] : by_slot) saved.ends[k] = impl_->blocks[slot / kBlockSize].row_size(slot % kBlockSize);
  for (std::size_t k = 1; k < n; ++k) saved.ends[k] += saved.ends[k - 1];
  saved.entries.resize(n ? saved.ends[n - 1] : 0);
  for (const auto& [slot, k] : by_slot) {
    const FrozenBlock& b = impl_->blocks[slot / kBlockSize];
    const int local = slot % kBlockSize;
    saved.bindings[k] = b.binding(local);
    const std::size_t size = b.row_size(local), begin = saved.ends[k] - size;
    for (std::size_t i = 0; i < size; ++i) saved.entries[begin + i] = b.entry(local, i);
  }
  return saved;
}

void Deformer::restore_rows(const SavedRows& rows) {
  if (rows.vertices.empty()) return;
  for (const NeighborWeight& e : rows.entries)
    if (e.id < 0 || static_cast<std::size_t>(e.id) >= impl_->ctx.nodes.size())
      throw std::invalid_argument("Deformer::restore_rows: node " + std::to_string(e.id) + " does not exist");
  impl_->refreeze(rows.vertices, cage_count_, nullptr, &rows);
}

std::vector<glm::dvec3> dffd_deform(std::span<const glm::dvec3> rest_vertices, std::vector<ControlPoint> controls,
                              const ControlPose& pose, DffdOptions options) {
  return Deformer(rest_vertices, std::move(controls), options).deform(pose);
}

}  // namespace handrig
