#pragma once
// Where the skeleton's bones lie in the skin: each joint's bone as a segment (to each child, or to
// the tip of the skin beyond a last joint), and which bone each mesh vertex belongs to. The
// auto-rig, the linear-blend-skinning baseline and the quality measurements share it.
#include <map>
#include <span>
#include <string>
#include <vector>

#include "rig/skeleton.h"

namespace handrig {

/// A bone, moved by `joint`: the segment from the joint's centre `a` to `b`.
struct BoneSegment {
  int joint;
  glm::dvec3 a, b;
};

/// Distance from `p` to the segment, mesh units.
double segment_distance(const BoneSegment& s, const glm::dvec3& p);

struct BoneLayout {
  std::vector<BoneSegment> segments;
  std::vector<glm::dvec3> tips;  ///< per joint: where its bone ends (a child's centre, or the skin's tip)
  /// Per vertex: the joint whose bone is nearest, or -1 below the root joint (the forearm stump,
  /// which no joint moves).
  std::vector<int> owner;
  /// Per vertex: the joint of the nearest bone of another joint, or -1.
  std::vector<int> runner_up;
  std::vector<double> owner_distance, runner_up_distance;  ///< per vertex, mesh units
};

/// The bones of `skeleton` in the skin `rest` (V vertices). A last joint's bone runs to its tip in
/// `tips` when there is one (keyed `{digit}_tip` for a joint `{digit}_...`: a file's tip joint),
/// else along its parent's direction to the farthest skin within 0.45 parent-bone lengths of that
/// line. Throws InputError when a last joint has no skin beyond it (the skeleton does not sit in
/// the mesh).
BoneLayout bone_layout(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const std::map<std::string, glm::dvec3>& tips = {});

/// Unit direction of joint j's bone: towards the mean of its children's centres, or its tip.
glm::dvec3 bone_direction(const Skeleton& skeleton, const BoneLayout& layout, int j);

}  // namespace handrig
