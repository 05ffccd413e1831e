// The repair pass's crossing links (src/rig/autorig_repair.cpp: counted from the skin inside each
// Delaunay cell's circumsphere, kept up to date cell by cell as points come and go; after the pass
// weighed again only where the natural neighbours differ from the first scan's) against the
// definition: the frozen rows of every free vertex beyond the webs, on the bundled hand, before the
// pass and after it.
#include <gtest/gtest.h>

#include "dffd/box3.h"
#include "mesh/mesh_io.h"
#include "rig/autorig.h"
#include "rig/autorig_repair.h"
#include "rig/hand_skeleton.h"
#include "rig/rig_deformer.h"

namespace handrig {
namespace {

const std::string kAssets = std::string(HANDRIG_SOURCE_DIR) + "/assets/";

std::vector<CrossingLink> frozen_links(const Rig& rig, const Mesh& mesh, const BoneLayout& bones, std::span<const char> beyond) {
  const RigDeformer frozen(rig, mesh.positions);
  return crossing_links(frozen.rig(), frozen.motions(), frozen.deformer(), bones.owner, beyond);
}

TEST(AutorigRepair, FindsTheLinksOfTheFrozenRowsOnTheBundledHand) {
  const Mesh mesh = read_mesh(kAssets + "hand.obj");
  const Skeleton skeleton = hand_skeleton(default_hand_joints());
  AutorigOptions no_repair;
  no_repair.repair_rounds = 0;
  const Rig placed = autorig(mesh, skeleton, "hand.obj", no_repair);
  const BoneLayout bones = bone_layout(mesh.positions, placed.skeleton);
  const std::vector<char> beyond = beyond_the_webs(mesh.positions, placed.skeleton, bones);

  Rig repaired = placed;
  Box3 box;
  for (const glm::dvec3& p : mesh.positions) box.extend(p);
  const double step = 0.02 * box.diagonal();  // any step: the links before do not depend on it
  const RepairResult result = repair_crossing_links(repaired, mesh.positions, bones, step);
  ASSERT_GT(result.added.size(), 5u) << "too few points added to test the updates";
  const std::vector<CrossingLink> before = frozen_links(placed, mesh, bones, beyond);
  const std::vector<CrossingLink> after = frozen_links(repaired, mesh, bones, beyond);
  EXPECT_GT(before.size(), 500u);
  EXPECT_EQ(result.links_before, before.size());
  EXPECT_EQ(result.links_after, after.size());
  EXPECT_LT(after.size(), before.size());
  // The largest weight a vertex takes from points that do not follow it: the rows' single
  // precision apart, the same.
  const auto worst = [](const std::vector<CrossingLink>& links) {
    double out = 0;
    for (std::size_t i = 0, j = 0; i < links.size(); i = j) {
      double sum = 0;
      for (j = i; j < links.size() && links[j].vertex == links[i].vertex; ++j) sum += links[j].u;
      out = std::max(out, sum);
    }
    return out;
  };
  EXPECT_NEAR(result.worst_before, worst(before), 1e-6);
  EXPECT_NEAR(result.worst_after, worst(after), 1e-6);
}

}  // namespace
}  // namespace handrig
