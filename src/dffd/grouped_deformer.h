#pragma once
// DFFD frames for control points that move in rigid groups (DESIGN.md §2): when every control
// point of group b moves by one rigid motion p' = R_b p + t_b with Jacobian R_b, a vertex's
// x' = sum_i alpha_i p'_i + J_i beta_i collapses per group to R_b S_b + A_b t_b, with
// S_b = sum_{i in b} alpha_i p_i + beta_i and A_b = sum_{i in b} alpha_i fixed at rest. A posed
// rig is such a pose (posing.h: one motion per role and joints), so a vertex costs about as much
// as linear blend skinning with as many influences as its row has groups (typically 2-5).
//
// Rows are frozen from a Deformer's rows (the same float-rounded coordinates) as
//   Plain (no weighted neighbour):  x' = x + sum_b (R_b - I) S_b + A_b t*_b,
//   one weighted neighbour k (weight w): its normalised coordinate l = w u_k / sum_i w_i u_i moves
//   in [0, 1] and the others' are (1 - l) u_i / sum_{i != k} u_i, so x' is a cubic in l, kept as
//   its values at l_m = 0, 1/3, 2/3, 1 (each linear in the motions) and Lagrange's L_m(l):
//   x' = X + sum_m L_m(l) sum_b (R_b - I) S_bm + A_bm t*_b,
//   X = x + ((w - 1) u_k / D) (p_k - x), D = sum_i w_i u_i: the point the weight pulls x to at
//   rest, as Deformer::deform takes it (so that the rest pose is exact whatever the rounding of u);
// S_b(m) = sum_{i in b} alpha_i (p_i - o) + beta_i relative to the mesh's centre o, and
// t*_b = (R_b - I) o + t_b the group's motion of o.
// S and A are kept in float (16 bytes a group of a row), so the error against Deformer::deform
// is a few 2^-24 of |R_b - I| |S_b| + |A_b| |t*_b|: zero at rest. Rows with
// several weighted neighbours (and any pose whose weights differ from 1 at a node not weighted
// at the freeze) take the Deformer's own evaluation.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "dffd/deformer.h"

namespace handrig {

/// A group's rigid motion for one frame: p' = rotation p + translation; Jacobian = rotation.
struct GroupMotion {
  glm::dmat3 rotation{1.0};
  glm::dvec3 translation{};
};

struct GroupFrame;  // a group's motion as the kernel reads it (grouped_deformer.cpp)

namespace grouped {
/// How a row is evaluated.
enum class Kind : std::uint8_t { Fixed, Single, Grouped, Weighted, Generic };
/// One group's (S, A) in a row: S relative to the mesh's centre.
struct alignas(16) Term {
  float s[3];
  float a;
  bool operator==(const Term&) const = default;
};
/// A row with one weighted neighbour: D = others + w u, l = w u / D.
struct WeightedRow {
  double others;  ///< the sum of the other neighbours' coordinates
  double u;       ///< the weighted neighbour's coordinate as the Deformer keeps it
  std::uint32_t node;
  bool operator==(const WeightedRow&) const = default;
};
}  // namespace grouped

/// How many rows each path evaluates.
struct GroupedRowCounts {
  std::size_t grouped = 0;   ///< no weighted neighbour (or one neighbour only): one term a group
  std::size_t weighted = 0;  ///< one weighted neighbour: four terms a group
  std::size_t generic = 0;   ///< several weighted neighbours: the Deformer's path
  std::size_t fixed = 0;     ///< outside the hull: at rest
  std::size_t terms = 0;     ///< group terms over all rows (16 bytes each)
  std::size_t weighted_terms = 0;  ///< of which in the weighted rows (four a group)
  bool operator==(const GroupedRowCounts&) const = default;
};

class GroupedDeformer {
 public:
  /// Freezes the group terms of `deformer`'s rows; `group_of_control` (deformer.control_count()
  /// entries) puts each control point in one of `group_count` groups. Cage corners never move
  /// and form a group of their own. On all cores of `deformer`'s options. Throws
  /// std::invalid_argument for a group index out of range or a wrong count.
  GroupedDeformer(const Deformer& deformer, std::span<const int> group_of_control, int group_count);

  /// Brings the terms in step with `deformer` after local edits of the one they were frozen from
  /// (Deformer::insert_control_point, remove_control_point, move_control_point,
  /// set_control_point_weight, restore_rows): `node_of_old` maps each node the terms were frozen
  /// over to its index in `deformer` now (-1: removed); `vertices` (sorted, unique) are the rows
  /// the edits changed — every row holding a removed, moved or re-weighted node among them, as the
  /// Deformer's EditStats::previous lists them; `group_of_control` and `group_count` the groups
  /// now, as for the constructor. Those rows are frozen anew from their content alone; the others
  /// keep their terms, their node and group indices renumbered. When the groups changed other than
  /// by renumbering (a point put in another group, two groups merged), every row is frozen anew
  /// (in parallel), as it is when a kept row is seen to name a removed node or to be weighted by
  /// a node no longer weighted (rows the edits changed but did not list). The result equals
  /// GroupedDeformer(deformer, group_of_control, group_count) (operator==). Returns whether every
  /// row was frozen anew. Throws std::invalid_argument for wrong sizes or indices.
  bool update(const Deformer& deformer, std::span<const int> group_of_control, int group_count,
              std::span<const int> node_of_old, std::span<const int> vertices);

  /// The same frozen state (terms compared as numbers; capacities aside).
  bool operator==(const GroupedDeformer&) const = default;

  int group_count() const { return group_count_; }
  std::size_t vertex_count() const { return rest_.size(); }
  const GroupedRowCounts& counts() const { return counts_; }
  /// Heap bytes of the per-vertex state (rest positions, offsets, kinds, terms, weighted rows).
  std::size_t bytes() const;

  /// The deformed mesh when group b moves by motions[b] (group_count() entries) and control
  /// point k has weight weights[k] (empty: the control points' own weights). `deformer` is the
  /// one this was frozen from, unedited since (checked by its sizes only). `out` has
  /// vertex_count() entries. Throws InputError like Deformer::deform for bad sizes or weights.
  void deform(const Deformer& deformer, std::span<const GroupMotion> motions, std::span<const double> weights,
              std::span<glm::dvec3> out) const;

  /// The groups' motions in `pose` when it is group-rigid: every control point's Jacobian given
  /// and equal to its group's first point's, every position within 1e-9 of the rig's size of
  /// that motion, every weight 1 where the freeze saw weight 1. nullopt otherwise (a point
  /// dragged alone): then Deformer::deform(pose) is the way.
  std::optional<std::vector<GroupMotion>> motions_of(const Deformer& deformer, const ControlPose& pose) const;

  /// deform(motions_of(pose)) when the pose is group-rigid, else deformer.deform(pose). Returns
  /// whether the grouped path was taken. Vertices bound to one control point (constraint points)
  /// are put exactly on its position in `pose`, as Deformer::deform puts them, and the rows left
  /// to the Deformer are evaluated for `pose` itself.
  bool deform(const Deformer& deformer, const ControlPose& pose, std::span<glm::dvec3> out) const;

 private:
  using Kind = grouped::Kind;
  using Term = grouped::Term;
  using WeightedRow = grouped::WeightedRow;
  static constexpr std::size_t kChunk = 256;  // rows a task takes
  struct ChunkStart {
    std::uint32_t weighted = 0, single = 0;  // indices of the chunk's first weighted row and Single row
    bool operator==(const ChunkStart&) const = default;
  };
  struct Rows;  // some rows frozen, one after another (grouped_deformer.cpp)
  // The node-level state (groups, rest positions, weighted flags, first points, size) for `deformer`.
  void set_nodes(const Deformer& deformer, std::span<const int> group_of_control, int group_count);
  // Every row frozen anew, over the node-level state.
  void freeze_all(const Deformer& deformer);
  // Freezes row `v` onto `rows`.
  void freeze_row(const Deformer& deformer, int v, Rows& rows) const;
  void count_rows();
  // Rows of chunk `chunk` but the Generic ones into out (by vertex); frames and motions by group
  // (the cage's last), weights by node.
  void deform_chunk(std::size_t chunk, const GroupFrame* frames, const GroupMotion* motions, const double* node_weights,
                    const glm::dvec3* node_posed, glm::dvec3* out) const;
  // deform(motions, weights, out) with the control points' positions, the Deformer's paths' pose
  // and the rows bound to one node taken from `pose` (its motions `motions`) when given.
  void deform(const Deformer& deformer, std::span<const GroupMotion> motions, std::span<const double> weights,
              const ControlPose* pose, std::span<glm::dvec3> out) const;
  // A ControlPose of the same motions and weights, for the Deformer's paths.
  ControlPose control_pose(const Deformer& deformer, std::span<const GroupMotion> motions,
                           std::span<const double> weights) const;

  int group_count_ = 0;
  std::size_t control_count_ = 0;
  int cage_count_ = 0;
  glm::dvec3 origin_{};
  double size_ = 0;  // the box diagonal of nodes and mesh
  glm::dvec3 rest_low_{}, rest_high_{};  // the mesh's box
  std::vector<int> group_of_node_;        // cage corners: group_count_
  std::vector<std::uint8_t> weighted_;    // by node, as the Deformer saw them
  std::vector<glm::dvec3> node_rest_;     // by node
  std::vector<glm::dvec3> rest_;          // by vertex
  std::vector<std::uint32_t> offsets_;    // by vertex + 1: into terms_ and group_
  std::vector<Kind> kind_;
  std::vector<Term> terms_;               // Weighted rows: four a group (m = 0..3)
  std::vector<std::uint16_t> group_;      // by term
  std::vector<WeightedRow> weighted_rows_;  // in vertex order
  std::vector<std::uint32_t> single_node_;  // the Single rows' nodes, in vertex order
  std::vector<ChunkStart> chunk_start_;
  std::vector<int> first_of_group_;       // a control point of each group, or -1
  std::vector<int> generic_;              // vertices on the Deformer's path
  GroupedRowCounts counts_;
};

}  // namespace handrig
