// The bone layout on all cores with its pruned scan of the bones gives, vertex by vertex, exactly
// what one scan of every bone per vertex in order gives (the straightforward form it replaced,
// restated below), on the bundled hand in its file's order and with its vertices sorted along an
// axis (compact blocks, so that most bones are pruned).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "mesh/hand_generator.h"
#include "mesh/mesh_io.h"
#include "rig/bone_layout.h"
#include "rig/hand_skeleton.h"

namespace handrig {
namespace {

struct Nearest {
  std::vector<int> owner, runner_up;
  std::vector<double> owner_distance, runner_up_distance;
};

// Every bone for every vertex, in the order of the segments.
Nearest serial_scan(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const BoneLayout& layout) {
  const int root = skeleton.order().front();
  const glm::dvec3 up = bone_direction(skeleton, layout, root);
  Nearest n;
  for (const glm::dvec3& x : rest) {
    double best = INFINITY, second = INFINITY;
    int best_joint = -1, second_joint = -1;
    for (const BoneSegment& s : layout.segments) {
      const double d = segment_distance(s, x);
      if (d < best) {
        if (s.joint != best_joint) second = best, second_joint = best_joint;
        best = d, best_joint = s.joint;
      } else if (d < second && s.joint != best_joint) {
        second = d, second_joint = s.joint;
      }
    }
    n.owner.push_back(glm::dot(x - skeleton.joint(root).center, up) >= 0 ? best_joint : -1);
    n.runner_up.push_back(second_joint);
    n.owner_distance.push_back(best);
    n.runner_up_distance.push_back(second);
  }
  return n;
}

// The farthest skin along a last joint's parent direction, as the layout's tips are defined.
double serial_reach(std::span<const glm::dvec3> rest, const glm::dvec3& c, const glm::dvec3& d, double radius) {
  double reach = -1;
  for (const glm::dvec3& x : rest) {
    const double t = glm::dot(x - c, d);
    if (t > reach && glm::length(x - c - d * t) < radius) reach = t;
  }
  return reach;
}

void expect_serial(std::span<const glm::dvec3> rest, const Skeleton& skeleton, const std::string& what) {
  const BoneLayout layout = bone_layout(rest, skeleton);
  const Nearest n = serial_scan(rest, skeleton, layout);
  ASSERT_EQ(layout.owner.size(), rest.size());
  std::size_t owners = 0;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    ASSERT_EQ(layout.owner[v], n.owner[v]) << what << " vertex " << v;
    ASSERT_EQ(layout.runner_up[v], n.runner_up[v]) << what << " vertex " << v;
    ASSERT_EQ(layout.owner_distance[v], n.owner_distance[v]) << what << " vertex " << v;
    ASSERT_EQ(layout.runner_up_distance[v], n.runner_up_distance[v]) << what << " vertex " << v;
    owners += layout.owner[v] >= 0;
  }
  EXPECT_GT(owners, rest.size() / 2) << what;
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const Joint& joint = skeleton.joint(j);
    bool last = true;
    for (std::size_t k = 0; k < skeleton.size(); ++k) last = last && skeleton.joint(k).parent != static_cast<int>(j);
    if (!last) continue;
    const glm::dvec3 from = skeleton.joint(joint.parent).center;
    const glm::dvec3 d = glm::normalize(joint.center - from);
    const double reach = serial_reach(rest, joint.center, d, 0.45 * glm::distance(joint.center, from));
    EXPECT_EQ(layout.tips[j], joint.center + d * reach) << what << " " << joint.name;
  }
}

TEST(BoneLayoutParallel, EqualsTheSerialScanOnTheBundledHand) {
  const Mesh mesh = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  const Skeleton skeleton = hand_skeleton(default_hand_joints());
  expect_serial(mesh.positions, skeleton, "file order");
  std::vector<glm::dvec3> sorted = mesh.positions;
  std::sort(sorted.begin(), sorted.end(), [](const glm::dvec3& a, const glm::dvec3& b) { return a.y < b.y; });
  expect_serial(sorted, skeleton, "sorted along y");
}

}  // namespace
}  // namespace handrig
