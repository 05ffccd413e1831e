// The auto-rig's targets (issue 16 part 3) on hands nobody tuned it for (tests/support/hand_family.h:
// the bundled hand decimated to about 1,200 vertices with uv seams, in metres with its fingers along
// -y, mirrored, turned, opened at the wrist) and on the bundled hand itself, measured by
// autorig_measures.h from the rig API: crosstalk beyond the webs under 0.1% of the hand's length,
// carried segments rigid to 0.5%, no non-finite vertex, the fist's faces turned over no worse for
// the repair pass, and no point the repair pass added linked to skin that may not follow
// it; the repair pass itself on a constructed case.
#include <gtest/gtest.h>

#include <cstdio>

#include "mesh/primitives.h"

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

testing::WorstMeasures measured(const Rig& rig, const Mesh& mesh, const std::map<std::string, glm::dvec3>& tips) {
  const RigDeformer deformer(rig, mesh.positions);
  return testing::measure_targets(deformer, mesh, bone_layout(mesh.positions, rig.skeleton, tips));
}

/// Rigs `mesh` with and without the repair pass (on by default) and checks the targets on the
/// default rig, the repair against the rig without it.
void expect_targets(const Mesh& mesh, const Skeleton& skeleton, const std::map<std::string, glm::dvec3>& tips, double length,
                    const std::string& what) {
  AutorigOptions options;
  options.tips = tips;
  ASSERT_EQ(options.repair_rounds, kRepairRounds) << "the repair pass is on by default";
  const AutorigResult result = autorig_with_report(mesh, skeleton, what + ".glb", options);
  const Rig& rig = result.rig;
  options.repair_rounds = 0;
  const Rig unrepaired = autorig(mesh, skeleton, what + ".glb", options);
  const testing::WorstMeasures w = measured(rig, mesh, tips), before = measured(unrepaired, mesh, tips);
  report(what + " without the repair pass", before, length);
  report(what, w, length);
  EXPECT_EQ(w.non_finite, 0) << what;
  EXPECT_LT(w.crosstalk.crosstalk, 0.001 * length) << what << ": crosstalk in " << w.crosstalk.pose;
  EXPECT_LT(w.rigidity.rigidity, 0.005 * length) << what << ": rigidity in " << w.rigidity.pose;
  // The fist's faces turned over (target: under 1%, none away from creases; the webs and the
  // quality tool's creases: test_autorig_quality_targets.cpp): this cruder crease (half a bone
  // from a bent joint) leaves a few where the fingers press into the palm, as many as without the
  // repair pass, which adds at most 5% of them.
  EXPECT_LE(w.fist.flipped_away, before.fist.flipped_away) << what;
  EXPECT_LE(w.fist.flipped, 1.05 * before.fist.flipped + 1) << what;
  // The direct properties, on the welded skin the rig was built on: no point the repair added is
  // a natural neighbour of a vertex that may not take weight from it (anywhere: webs and palm
  // too), and most links beyond the webs are cut (the rest could only be cut by points that would
  // link another digit's skin; they move nothing measurable above).
  const VertexWeld weld = weld_equal_positions(mesh.positions);
  const Mesh welded = welded_mesh(mesh, weld);
  const RigDeformer on_welded(rig, welded.positions);
  const BoneLayout welded_bones = bone_layout(welded.positions, rig.skeleton, tips);
  std::vector<char> added(on_welded.deformer().nodes().size(), 0);
  for (const RepairedLink& r : result.repair.added) added[on_welded.deformer().node_of_control(*rig.point_index(r.point_id))] = 1;
  ASSERT_FALSE(result.repair.added.empty()) << what;
  for (const CrossingLink& l : crossing_links(on_welded.rig(), on_welded.motions(), on_welded.deformer(), welded_bones.owner))
    EXPECT_FALSE(added[l.node]) << what << ": vertex " << l.vertex << " takes " << l.u << " from repair point " << l.node;
  EXPECT_GT(result.repair.links_before, 0u) << what;
  EXPECT_LT(result.repair.links_after, result.repair.links_before) << what;
  EXPECT_LE(result.repair.heavy_after, result.repair.links_after) << what;
  EXPECT_EQ(crossing_links(on_welded.rig(), on_welded.motions(), on_welded.deformer(), welded_bones.owner,
                           beyond_the_webs(welded.positions, rig.skeleton, welded_bones)).size(), result.repair.links_after) << what;
}

class AutorigTargets : public ::testing::TestWithParam<TargetCase> {};

TEST_P(AutorigTargets, HoldOnTheFamilyHand) {
  const testing::FamilyHand h = family_hand(GetParam());
  expect_targets(h.mesh, h.truth, h.tips, h.length, h.name);
}

INSTANTIATE_TEST_SUITE_P(Family, AutorigTargets,
                         ::testing::Values(TargetCase{"right_m_down_y", kDownY}, TargetCase{"left", kLeft},
                                           TargetCase{"rotated", kRotated}, TargetCase{"open_wrist", kDownY, true}),
                         [](const auto& info) { return info.param.name; });

TEST(AutorigTargetsBundled, HoldOnTheBundledHand) {
  const Mesh mesh = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  const Skeleton skeleton = hand_skeleton(default_hand_joints());
  const BoneLayout bones = bone_layout(mesh.positions, skeleton);
  double length = 0;
  for (const glm::dvec3& t : bones.tips) length = std::max(length, glm::distance(t, skeleton.joint(skeleton.order().front()).center));
  expect_targets(mesh, skeleton, {}, length, "bundled");
}

// Two digits side by side along +y from a palm, each with a ring of points around its second
// segment; a vertex on the first digit's second segment, nearer the second digit than its own
// points, takes weight from the second digit's points. The repair pass adds points of its own
// segment between them until no link is left, each moved by the first digit's joint.
TEST(AutorigRepair, CutsAVertexsLinkToAnotherDigitsPoint) {
  const Dof flex{"flex", {1, 0, 0}, -180, 180};
  Rig rig;
  rig.skeleton = Skeleton({{"wrist", -1, {0, 0, 0}, {flex}},
                           {"index_cmc", 0, {-1, 0, 0}, {flex}},
                           {"index_mcp", 1, {-1, 1, 0}, {flex}},
                           {"thumb_cmc", 0, {1, 0, 0}, {flex}},
                           {"thumb_mcp", 3, {1, 1, 0}, {flex}}});
  const auto ring = [&](double x, const std::string& joint) {
    Wrinkle w;
    w.name = w.joint = joint;
    for (double y : {1.5, 2.5, 3.5})
      for (int k = 0; k < 6; ++k) {
        const double a = k * 3.14159265358979 / 3;
        const int id = static_cast<int>(rig.points.size());
        rig.points.push_back({id, PointKind::Standard, {x + 0.5 * std::cos(a), y, 0.5 * std::sin(a)}, 1.0, {}, {}, {}});
        w.influenced_points.push_back(id);
      }
    rig.wrinkles.push_back(w);
  };
  ring(-1, "index_mcp");
  ring(1, "thumb_mcp");
  // The skin: a vertex inside each ring, and the linked one out on the index's side facing the thumb.
  const std::vector<glm::dvec3> rest{{-1, 2.5, 0}, {1, 2.5, 0}, {-0.3, 2.5, 0}};
  BoneLayout bones;
  bones.tips = {{0, 1, 0}, {-1, 1, 0}, {-1, 3.6, 0}, {1, 1, 0}, {1, 3.6, 0}};
  bones.owner = {2, 4, 2};
  const int linked = 2, thumb_point = 18 + 6 + 3;  // the thumb's ring at y 2.5, its point nearest the index
  {
    const RigDeformer before(rig, rest);
    const std::vector<CrossingLink> links = crossing_links(before.rig(), before.motions(), before.deformer(), bones.owner);
    ASSERT_TRUE(std::any_of(links.begin(), links.end(), [&](const CrossingLink& l) {
      return l.vertex == linked && l.node == before.deformer().node_of_control(thumb_point);
    })) << "the constructed vertex is not linked to the thumb's point";
  }
  Rig repaired = rig;
  const RepairResult result = repair_crossing_links(repaired, rest, bones, 0.3);
  EXPECT_GT(result.links_before, 0u);
  EXPECT_EQ(result.links_after, 0u);
  ASSERT_FALSE(result.added.empty());
  const RigDeformer after(repaired, rest);
  EXPECT_TRUE(crossing_links(after.rig(), after.motions(), after.deformer(), bones.owner).empty());
  bool for_linked = false;
  for (const RepairedLink& r : result.added) {
    SCOPED_TRACE(r.point_id);
    for_linked = for_linked || r.vertex == linked;
    // Moved with the linked vertex's segment.
    const int k = *repaired.point_index(r.point_id);
    const PointMotion& m = after.motions().motions[k];
    ASSERT_EQ(m.joints.size(), 1u);
    EXPECT_EQ(repaired.skeleton.joint(m.joints[0]).name, r.joint);
    EXPECT_EQ(r.joint, repaired.skeleton.joint(bones.owner[r.vertex]).name);
  }
  EXPECT_TRUE(for_linked);
  // Bending the thumb now leaves the index's vertex still.
  JointAngles a = repaired.skeleton.rest_angles();
  a[4][0] = 60;
  EXPECT_LT(glm::distance(after.pose(a)[linked], rest[linked]), 1e-12);
  EXPECT_GT(glm::distance(RigDeformer(rig, rest).pose(a)[linked], rest[linked]), 1e-6);
  // The weight it reports is the frozen rows': the linked vertex's coordinates of the far points
  // before (the largest sum), none after; the rows hold them in single precision.
  double weight = 0;
  {
    const RigDeformer before(rig, rest);
    for (const CrossingLink& l : crossing_links(before.rig(), before.motions(), before.deformer(), bones.owner))
      if (l.vertex == linked) weight += l.u;
  }
  EXPECT_GT(weight, 0.0);
  EXPECT_GE(result.worst_before, weight - 1e-6);
  EXPECT_EQ(result.worst_after, 0.0);
  // A tolerance over every link's coordinate leaves the rig as it was.
  Rig tolerant = rig;
  const RepairResult none = repair_crossing_links(tolerant, rest, bones, 0.3, 6, 0, 1.0);
  EXPECT_TRUE(none.added.empty());
  EXPECT_EQ(none.links_after, none.links_before);
  EXPECT_EQ(tolerant.points.size(), rig.points.size());
}

}  // namespace
}  // namespace handrig
