// The auto-rig's targets (issue 16 part 3) on hands nobody tuned it for (tests/support/hand_family.h:
// the bundled hand decimated to about 1,200 vertices with uv seams, in metres with its fingers along
// -y, mirrored, turned, opened at the wrist) and on the bundled hand itself, measured by
// autorig_measures.h from the rig API: crosstalk beyond the webs under 0.1% of the hand's length,
// carried segments rigid to 0.5%, fist faces turned over under 1% and none away from the creases,
// no non-finite vertex, and no vertex with a natural neighbour of another digit or of a segment it
// does not belong to once the repair pass has run.
#include <gtest/gtest.h>

#include <cstdio>

#include "autorig_measures.h"
#include "mesh/mesh_io.h"
#include "mesh/vertex_weld.h"
#include "rig/autorig.h"
#include "rig/autorig_repair.h"
#include "rig/hand_skeleton.h"
#include "support/hand_family.h"

namespace handrig {
namespace {

struct TargetCase {
  std::string name;
  std::array<double, 9> m;
  bool open = false;
};

// Fingers along -Y in metres (turned 180 degrees about z), as the third-party hand.
const std::array<double, 9> kDownY = {-0.01, 0, 0, 0, -0.01, 0, 0, 0, 0.01};
const std::array<double, 9> kLeft = {0.01, 0, 0, 0, -0.01, 0, 0, 0, 0.01};
const std::array<double, 9> kRotated = {0, 0, 0.01, 0.01, 0, 0, 0, 0.01, 0};

testing::FamilyHand family_hand(const TargetCase& c) {
  static const testing::FamilyHand plain = testing::bundled_family_hand(HANDRIG_SOURCE_DIR, 1200);
  testing::FamilyHand h = testing::transformed(plain, c.m, {0.01, -0.02, 0.03}, c.name);
  if (c.open) h = testing::without_wrist_cap(h, 0.03);
  return h;
}

void report(const std::string& what, const testing::WorstMeasures& w, double length) {
  std::printf("%s: crosstalk %.3f%% (%s), rigidity %.3f%% (%s), fist faces turned over %d of %d (%d away from creases), non-finite %d\n",
              what.c_str(), 100 * w.crosstalk.crosstalk / length, w.crosstalk.pose.c_str(), 100 * w.rigidity.rigidity / length,
              w.rigidity.pose.c_str(), w.fist.flipped, w.fist.faces, w.fist.flipped_away, w.non_finite);
}

void expect_targets(const Rig& rig, const Mesh& mesh, const std::map<std::string, glm::dvec3>& tips, double length, const std::string& what) {
  const RigDeformer deformer(rig, mesh.positions);
  const BoneLayout bones = bone_layout(mesh.positions, rig.skeleton, tips);
  const testing::WorstMeasures w = testing::measure_targets(deformer, mesh, bones);
  report(what, w, length);
  EXPECT_EQ(w.non_finite, 0) << what;
  EXPECT_LT(w.crosstalk.crosstalk, 0.001 * length) << what << ": crosstalk in " << w.crosstalk.pose;
  EXPECT_LT(w.rigidity.rigidity, 0.005 * length) << what << ": rigidity in " << w.rigidity.pose;
  EXPECT_LT(w.fist.flipped, 0.01 * w.fist.faces) << what << ": fist faces turned over";
  EXPECT_EQ(w.fist.flipped_away, 0) << what << ": fist faces turned over away from the creases";
  // The direct property: no natural neighbour across digits or segments after the repair pass.
  const VertexWeld weld = weld_equal_positions(mesh.positions);
  const Mesh welded = welded_mesh(mesh, weld);
  const RigDeformer on_welded(rig, welded.positions);
  const BoneLayout welded_bones = bone_layout(welded.positions, rig.skeleton, tips);
  EXPECT_EQ(crossing_links(on_welded.rig(), on_welded.motions(), on_welded.deformer(), welded_bones.owner).size(), 0u) << what;
}

class AutorigTargets : public ::testing::TestWithParam<TargetCase> {};

TEST_P(AutorigTargets, HoldOnTheFamilyHand) {
  const testing::FamilyHand h = family_hand(GetParam());
  AutorigOptions options;
  options.tips = h.tips;
  const Rig rig = autorig(h.mesh, h.truth, h.name + ".glb", options);
  expect_targets(rig, h.mesh, h.tips, h.length, h.name);
}

INSTANTIATE_TEST_SUITE_P(Family, AutorigTargets,
                         ::testing::Values(TargetCase{"right_m_down_y", kDownY}, TargetCase{"left", kLeft},
                                           TargetCase{"rotated", kRotated}, TargetCase{"open_wrist", kDownY, true}),
                         [](const auto& info) { return info.param.name; });

TEST(AutorigTargetsBundled, HoldOnTheBundledHand) {
  const Mesh mesh = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  const Skeleton skeleton = hand_skeleton(default_hand_joints());
  const Rig rig = autorig(mesh, skeleton, "hand.obj");
  const BoneLayout bones = bone_layout(mesh.positions, skeleton);
  double length = 0;
  for (const glm::dvec3& t : bones.tips) length = std::max(length, glm::distance(t, skeleton.joint(skeleton.order().front()).center));
  expect_targets(rig, mesh, {}, length, "bundled");
}

}  // namespace
}  // namespace handrig
namespace handrig {
TEST(AutorigDiag, Links) {
  const Mesh mesh = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  const Skeleton skeleton = hand_skeleton(default_hand_joints());
  const Rig rig = autorig(mesh, skeleton, "hand.obj");
  const BoneLayout bones = bone_layout(mesh.positions, skeleton);
  const RigDeformer d(rig, mesh.positions);
  std::map<std::string, int> kinds;
  std::map<std::string, double> umax;
  for (const CrossingLink& l : crossing_links(d.rig(), d.motions(), d.deformer(), bones.owner)) {
    std::string a = bones.owner[l.vertex] >= 0 ? skeleton.joint(bones.owner[l.vertex]).name : "-";
    std::string b = "cage";
    if (l.node >= d.deformer().cage_count()) {
      const PointMotion& m = d.motions().motions[l.node - d.deformer().cage_count()];
      b = m.joints.empty() ? "still" : skeleton.joint(m.joints[0]).name + (m.role == PointMotion::Role::Line ? "/line" : "");
    }
    ++kinds[a + " <- " + b];
    for (auto& n : d.deformer().row(l.vertex)) if (n.id == l.node) umax[a + " <- " + b] = std::max(umax[a + " <- " + b], n.u);
  }
  for (auto& [k, n] : kinds) std::printf("%6d %.4f %s\n", n, umax[k], k.c_str());
}
}
