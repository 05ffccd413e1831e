#pragma once
// Dirichlet free-form deformation of a mesh by control points (DESIGN.md §2): a Deformer is frozen
// once per rest configuration and then deforms every frame in O(natural neighbours) per vertex.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "dffd/control_set.h"
#include "dffd/sibson.h"

namespace handrig {

class Delaunay;
struct Change;
struct FramePose;

struct DffdOptions {
  int degree = 3;  ///< 1 (Sibson-linear) or 3 (Farin's cubic Bezier simplex)
  CageSpec cage;
  int threads = 0;  ///< 0: all cores
  /// Keep the rows' coordinates in double too (8 bytes an entry more) and deform from them in
  /// double, computing each frame's coefficients anew (slow), instead of the default: coordinates
  /// rounded to float (4 bytes), the frame summed in float against the nodes' motions
  /// (row_kernel.h), within 1e-6 of the hand's size of the double rows for a bent finger and exact
  /// at rest (tests/unit/dffd/test_precision.cpp). For reference tests.
  bool double_coefficients = false;
};

/// Whether `a` and `b` freeze the same rows (degree and cage alike; threads and precision aside).
inline bool same_rows_settings(const DffdOptions& a, const DffdOptions& b) {
  return a.degree == b.degree && a.cage.enabled == b.cage.enabled && a.cage.scale == b.cage.scale;
}

/// How a mesh vertex is tied to the nodes.
enum class VertexBinding : std::uint8_t {
  Free,        ///< natural-neighbour coordinates over the nodes
  Constraint,  ///< bound to one constraint point: follows it exactly
  Outside,     ///< outside or on the hull (cage off): does not move
};

/// The deformed state of the control points for one frame. Sizes are the control point count.
struct ControlPose {
  std::vector<glm::dvec3> positions;                ///< p'_i
  std::vector<std::optional<glm::dmat3>> jacobians;  ///< J_i; empty or nullopt: least-squares estimate
  std::vector<double> weights;                ///< w_i; empty: the control points' own weights
};

/// A vertex and its Sibson coordinate with respect to one control point.
struct Influence {
  int vertex;
  double u;
};

/// The frozen rows of some vertices, copied out (Deformer::saved_rows) to be put back later
/// (Deformer::restore_rows). Node ids are as the Deformer numbered its nodes when they were copied.
struct SavedRows {
  std::vector<int> vertices;  ///< sorted, unique
  std::vector<VertexBinding> bindings;
  std::vector<std::size_t> ends;        ///< per vertex: the end of its row in `entries`
  std::vector<NeighborWeight> entries;  ///< the rows, one after another
  std::span<const NeighborWeight> row(std::size_t k) const {
    const std::size_t begin = k ? ends[k - 1] : 0;
    return {entries.data() + begin, entries.data() + ends[k]};
  }
};

/// `rows` without the vertices of `skip` (sorted).
SavedRows rows_without(const SavedRows& rows, const std::vector<int>& skip);

struct EditStats {
  bool full = false;          ///< the edit changed the cage or the hull: everything was re-frozen
  std::size_t recomputed = 0;  ///< vertices whose coordinates were recomputed
  /// A local edit's recomputed rows as they were before it (node ids as before it: a removed
  /// node still has its old id there). Empty after a full freeze.
  SavedRows previous;
};

/// Frozen DFFD of one mesh. Nodes are the cage corners (first, when the cage is on) followed by the
/// control points; frozen rows refer to node indices and are sorted by them.
class Deformer {
 public:
  /// Freezes. Throws InputError on degenerate input: fewer than 4 control points, all coplanar, two
  /// at one place (both named), non-finite numbers, an empty mesh, a bad constraint vertex.
  Deformer(std::span<const glm::dvec3> rest_vertices, std::vector<ControlPoint> controls, DffdOptions options = {});
  ~Deformer();
  Deformer(Deformer&&) noexcept;
  Deformer& operator=(Deformer&&) noexcept;

  std::size_t vertex_count() const;
  /// Bytes of the per-vertex state: rest positions, rows and their sums (capacities).
  /// The triangulation of the nodes and the vertex index of local edits are not counted.
  std::size_t frozen_bytes() const;
  std::size_t control_count() const { return controls_.size(); }
  int cage_count() const { return cage_count_; }
  int node_of_control(int k) const { return cage_count_ + k; }
  const std::vector<ControlPoint>& controls() const { return controls_; }
  const DffdOptions& options() const { return options_; }
  /// Rest positions of all nodes (cage corners, then control points).
  std::span<const glm::dvec3> nodes() const;
  /// Mesh vertex v at rest, as frozen.
  const glm::dvec3& rest_vertex(int v) const;
  /// Whether the rows treat node `node` as weighted (an inflation point or a weight other than 1
  /// at the freeze): only such nodes may take other weights without the slow general path.
  bool weighted_node(int node) const;
  /// The centre of the mesh's box: what single-precision positions are relative to.
  glm::dvec3 origin() const;
  /// Runs f in the deformer's task arena (options().threads threads).
  void run_in_arena(const std::function<void()>& f) const;

  /// Frozen coordinates of vertex v over the nodes, sorted by node index: as the deformer keeps
  /// them, rounded to float unless DffdOptions::double_coefficients. A copy (the rows are stored
  /// compressed).
  std::vector<NeighborWeight> row(int v) const;
  VertexBinding binding(int v) const;

  /// The deformed mesh for `pose`. `out` has vertex_count() entries.
  void deform(const ControlPose& pose, std::span<glm::dvec3> out) const;
  std::vector<glm::dvec3> deform(const ControlPose& pose) const;
  /// Only the vertices `vertices` (each < vertex_count()), from their coordinates in double:
  /// out[v] for v in `vertices`, the rest of `out` (vertex_count() entries) untouched. For the few
  /// rows another evaluator leaves to this one (grouped_deformer.h).
  void deform_vertices(const ControlPose& pose, std::span<const int> vertices, std::span<glm::dvec3> out) const;
  /// The same, summing the Bezier simplex term by term (a reference for tests; slow).
  std::vector<glm::dvec3> deform_reference(const ControlPose& pose) const;

  /// Least-squares Jacobian of each control point's motion over its Delaunay neighbours (cage
  /// excluded); identity where they do not span 3D.
  std::vector<glm::dmat3> estimate_jacobians(std::span<const glm::dvec3> deformed) const;

  /// Edits at rest with local re-freeze: only vertices whose coordinates change are recomputed.
  EditStats insert_control_point(const ControlPoint& point);
  EditStats remove_control_point(int k);
  EditStats move_control_point(int k, const glm::dvec3& rest);
  /// Changes kind or weight (not position) of control point k; rows are rebuilt only where the
  /// point's weighted flag or its bound vertex changes.
  EditStats set_control_point_weight(int k, PointKind kind, double weight);

  /// Whether the control set `controls` needs another cage than the one frozen (an edit to it then
  /// re-freezes everything).
  bool moves_cage(std::span<const ControlPoint> controls) const;

  /// Copies the rows of `vertices` (sorted, unique, each < vertex_count()).
  SavedRows saved_rows(std::span<const int> vertices) const;
  /// Puts rows copied earlier back, their node ids as the nodes are numbered now, and recomputes
  /// their coefficients: an undo then gives back exactly what the freeze computed instead of
  /// recomputing it (which sums the same coordinates in another order). The caller makes sure the
  /// rows fit the current control set.
  void restore_rows(const SavedRows& rows);

  /// Vertices whose coordinates involve control point k (its region of influence), by vertex.
  std::vector<Influence> region_of_influence(int k) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<ControlPoint> controls_;
  void full_freeze(const std::vector<ControlPoint>& controls);
  FramePose frame_pose(const ControlPose& pose) const;
  EditStats apply_edit(std::vector<ControlPoint> next, const std::function<Change(Delaunay&)>& edit,
                       std::vector<int> extra_vertices, int removed_node);
  DffdOptions options_;
  int cage_count_ = 0;
};

/// One-off DFFD: freeze and deform once.
std::vector<glm::dvec3> dffd_deform(std::span<const glm::dvec3> rest_vertices, std::vector<ControlPoint> controls,
                              const ControlPose& pose, DffdOptions options = {});

}  // namespace handrig
