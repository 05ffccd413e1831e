#pragma once
// The auto-rig's repair pass: after the freeze, every skin vertex whose natural neighbours (the
// frozen deformer's rows) include a point that does not move with the vertex's segment — a point
// of another digit, of a segment two or more joints away, a point that stays still or a cage corner
// under a moving segment — gets a point of its own segment on the way to that point, which cuts the
// link; the search repeats. An added point that would itself link skin that does not move with it
// (a neighbouring digit's web) is taken back and tried nearer its vertex. The pass freezes nothing:
// a vertex's crossing links are the barred points of the cells of the points' triangulation whose
// circumspheres hold it, counted from the skin found inside each cell's sphere (skin_by_owner.h,
// dffd/in_circumsphere.h), over every cell once and then only over the cells each edit destroyed or
// created; Sibson coordinates (natural_neighbor_sets.h) only for the linked vertices, to weigh the
// links it reports. No per-vertex query, so its cost follows the skin near crossing cells.
#include <span>
#include <string>
#include <vector>

#include "dffd/deformer.h"
#include "rig/bone_layout.h"
#include "rig/posing.h"
#include "rig/rig.h"

namespace handrig {

/// A vertex and a node of its row that do not belong together (node: the Deformer's numbering,
/// cage corners first).
struct CrossingLink {
  int vertex;
  int node;
  double u = 0;  ///< the vertex's Sibson coordinate for the node
};

/// A crossing link whose coordinate is over this moves its vertex by more than a thousandth of
/// the far point's motion: the repair pass counts those apart (RepairResult::heavy_before).
inline constexpr double kHeavyLink = 1e-3;

/// Whether a vertex of the bone of joint `owner` (-1: below the root, which nothing moves) may take
/// weight from a point moved by `joints` (empty: a point that stays still or a cage corner): one of
/// them is the owner, its parent or a child, or both are metacarpals of the palm (children of the
/// root other than the thumb's, `thumb_metacarpal`).
bool link_allowed(const Skeleton& skeleton, int owner, std::span<const int> joints, const std::string& thumb_metacarpal = "thumb_cmc");

/// Per vertex of `rest`, whether it lies on a digit beyond its web: on a phalanx two or more joints
/// below the root, or on the outer half of the bone of a joint one below a metacarpal (the proximal
/// phalanges, the thumb's). The palm and the webs, where the skin of neighbouring digits meets and
/// stretches between them, are left out: points of one digit cutting the links there crowd the
/// crease and turn faces over when both bend.
std::vector<char> beyond_the_webs(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const BoneLayout& bones);

/// The links of `deformer`'s rows (frozen from `rig`'s points, with motions `motions`) that are not
/// allowed, for free vertices with owners `owner` (per vertex, bone_layout.h) where `checked` (per
/// vertex; empty: all), by vertex then node. In parallel.
std::vector<CrossingLink> crossing_links(const Rig& rig, const PointMotions& motions, const Deformer& deformer,
                                         std::span<const int> owner, std::span<const char> checked = {});

/// A point the repair pass added, and the link it was put in to cut.
struct RepairedLink {
  int point_id;       ///< the new point's id in the rig
  std::string joint;  ///< the joint that moves it ("" : it stays still with the forearm)
  int vertex;         ///< the vertex whose link it cuts
  int cut_point;      ///< the id of the point on the other end, or -1 for a cage corner
};

struct RepairResult {
  std::vector<RepairedLink> added;
  std::size_t links_before = 0, links_after = 0;  ///< crossing links before the pass and after it
  std::size_t heavy_before = 0, heavy_after = 0;  ///< those whose coordinate is over kHeavyLink
  /// The largest weight a checked vertex takes from points that do not move with it (the sum of
  /// its crossing links' coordinates), before and after.
  double worst_before = 0, worst_after = 0;
  int rounds = 0;
  double seconds = 0;      ///< wall time of the pass
  double cpu_seconds = 0;  ///< processor time of the whole process (all threads) during it
};

/// Repairs `rig` (rest skin `rest`, V vertices, closed and welded; `bones` its layout) in place:
/// up to `max_rounds` rounds of: find crossing links beyond the webs, add for each linked vertex x and far
/// point p a standard point at x + min(|p - x| / 2, `step`) towards p, moved with x's bone (among
/// its joint's wrinkle's influenced points; in no wrinkle below the root), none within half its
/// step of another added in the same round. Then every added point that has become a natural
/// neighbour of a free vertex that may not take weight from it with a coordinate over `tolerance`
/// (0: any natural neighbour; link_allowed: another digit's skin,
/// its webs and the palm included, or a segment two joints away) is taken out again, until none is,
/// and its vertex's step is halved for the next round: the pass never links skin to a point that
/// does not move with it, so it cannot pull a neighbouring digit's web along. `step` in mesh units
/// (> 0). `threads`: at most that many (0: all cores). With `tolerance` > 0 only links over it are
/// cut (heaviest first is not implied: links are tried by vertex).
RepairResult repair_crossing_links(Rig& rig, std::span<const glm::dvec3> rest, const BoneLayout& bones, double step,
                                   int max_rounds = 6, int threads = 0, double tolerance = 0);

}  // namespace handrig
