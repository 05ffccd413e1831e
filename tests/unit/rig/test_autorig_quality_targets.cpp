// The auto-rig's targets (issue 16 part 3) measured as `handrig quality` measures them
// (src/quality: the webs from their crotches, creases with the skin's thickness), DFFD degree 3 with
// inflation, on the family's coarse hand (tests/support/hand_family.h) and on the bundled hand, with
// the repair pass (the default) against the same rig without it. Where a target is missed the
// check asserts the best reached and says so.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <optional>

#include "mesh/mesh_io.h"
#include "quality/measured_hand.h"
#include "quality/pose_measures.h"
#include "quality/quality_poses.h"
#include "quality/skinning.h"
#include "rig/autorig.h"
#include "rig/hand_skeleton.h"
#include "rig/pose_file.h"
#include "rig/posing.h"
#include "rig/rig_deformer.h"
#include "support/hand_family.h"

namespace handrig {
namespace {

/// Vertices inside the skin and self-intersecting pairs (beyond the rest skin's).
struct Contacts {
  long inside = 0, pairs = 0;
};

/// The worst of each measure over the single bends (crosstalk, rigidity, bent volume, the webs
/// per pose) and the fist.
struct Worst {
  double beyond_webs = 0, rigidity = 0, bent_volume = 0;
  std::string bent_pose;  ///< where bent_volume is ("middle MCP 90")
  std::map<std::string, double> webs;  ///< per pose ("ring MCP 90"): the webs' crosstalk
  quality::PoseMeasures fist;
  int fist_faces = 0;
  int non_finite = 0;
  /// Per kind of pose ("PIP 90", "MCP 90", "fist"), the worst over the digits, as `handrig
  /// quality` reports it: the DFFD's, and LBS's with the file's weights when measured with them.
  std::map<std::string, Contacts> contacts, file_lbs;
};

void worsen(Contacts& worst, const quality::PoseMeasures& m) {
  worst.inside = std::max(worst.inside, m.inside_vertices);
  worst.pairs = std::max(worst.pairs, m.intersecting_pairs);
}

/// `file`: the file's skin weights, for the LBS baseline's contacts (null: not measured).
Worst measure(const Rig& rig, const quality::MeasuredHand& hand, std::span<const glm::dvec3> rest, const std::string& digit,
              const quality::VertexWeights* file = nullptr) {
  const RigDeformer deformer(rig, rest);
  std::vector<quality::QualityPose> poses = quality::single_bends(rig.skeleton, digit.empty() ? std::nullopt : std::optional(digit), "rig");
  poses.push_back({"fist", "", read_pose(std::string(HANDRIG_SOURCE_DIR) + "/assets/poses/fist.pose.json", rig.skeleton)});
  Worst w;
  for (const quality::QualityPose& p : poses) {
    const JointAngles angles = resolve_pose(rig.skeleton, p.angles, p.kind).angles;
    const quality::PoseMeasures m = quality::measure_pose(hand, angles, forward_kinematics(rig.skeleton, angles), deformer.pose(angles));
    w.non_finite = std::max(w.non_finite, m.non_finite);
    worsen(w.contacts[p.kind], m);
    if (file) {
      const std::vector<Rigid> world = forward_kinematics(rig.skeleton, angles);
      worsen(w.file_lbs[p.kind], quality::measure_pose(hand, angles, world, quality::linear_blend(rest, *file, world)));
    }
    if (p.kind == "fist") {
      w.fist = m;
      w.fist_faces = static_cast<int>(hand.rest.triangles.size());
      continue;
    }
    w.beyond_webs = std::max(w.beyond_webs, m.crosstalk_beyond_webs);
    w.webs[p.digit + " " + p.kind] = m.crosstalk_webs;
    if (m.rigidity.vertex >= 0) w.rigidity = std::max(w.rigidity, m.rigidity.distance);
    if (std::abs(m.bent_volume) > w.bent_volume) w.bent_volume = std::abs(m.bent_volume), w.bent_pose = p.digit + " " + p.kind;
  }
  return w;
}

struct Expected {
  double fist_share;   ///< faces the fist may turn over (target 1%)
  double bent_volume;  ///< largest bent-segment volume change (target 3%)
  double beyond_webs = 0.001;  ///< crosstalk beyond the webs, a share of the length (target 0.1%)
  double webs_extra = 0.001;   ///< how much more the webs may move than without the repair (length)
  /// Per kind of pose where the file's LBS is not matched: the DFFD's contacts asserted instead
  /// (the target: no more than the file's LBS; a kind not named is bound at the file's LBS).
  std::map<std::string, Contacts> contacts_missed = {};
};

/// `file`: the mesh file's skin weights (per vertex, joint name and weight), or empty for none.
void expect_targets(const Mesh& mesh, const Skeleton& skeleton, const std::map<std::string, glm::dvec3>& tips, const std::string& digit,
                    const Expected& expected, const std::string& what,
                    const std::vector<std::vector<std::pair<std::string, double>>>& file_weights = {}) {
  const quality::MeasuredHand hand = quality::measured_hand(mesh, skeleton, tips);
  const double length = hand.hand_length;
  AutorigOptions options;
  options.tips = tips;
  const Rig repaired = autorig(mesh, skeleton, what + ".glb", options);
  options.repair_rounds = 0;
  const Rig plain = autorig(mesh, skeleton, what + ".glb", options);
  std::optional<quality::VertexWeights> file;
  if (!file_weights.empty()) file = quality::named_weights(file_weights, skeleton, mesh.vertex_count(), what);
  const Worst w = measure(repaired, hand, mesh.positions, digit, file ? &*file : nullptr), before = measure(plain, hand, mesh.positions, digit);
  for (const auto& [name, w0] : std::vector<std::pair<std::string, const Worst*>>{{"without the repair", &before}, {"with it", &w}})
    std::printf("%s %s: beyond the webs %.3f%%, rigidity %.3f%%, bent volume %.2f%% (%s), fist %d of %d faces turned over (%d away)\n",
                what.c_str(), name.c_str(), 100 * w0->beyond_webs / length, 100 * w0->rigidity / length, 100 * w0->bent_volume, w0->bent_pose.c_str(),
                w0->fist.turned_over, w0->fist_faces, w0->fist.turned_over_away);
  EXPECT_EQ(w.non_finite, 0);
  EXPECT_LT(w.beyond_webs, expected.beyond_webs * length) << what << ": crosstalk beyond the webs (target 0.1%)";
  EXPECT_LT(w.rigidity, 0.005 * length) << what << ": rigidity of carried segments (target 0.5%)";
  // The repair pass must not tear the webs (its points in the gaps once doubled the webs' crosstalk
  // of the bundled hand at ring MCP 90): in every pose they move no more than without it.
  for (const auto& [pose, webs] : w.webs)
    EXPECT_LE(webs, before.webs.at(pose) + expected.webs_extra * length) << what << ": the webs at " << pose << ": " << 100 * webs / length << "% against "
                                                           << 100 * before.webs.at(pose) / length << "% without the repair";
  EXPECT_EQ(w.fist.turned_over_away, 0) << what << ": fist faces turned over away from creases (target: none)";
  EXPECT_LE(w.fist.turned_over, expected.fist_share * w.fist_faces) << what << ": fist faces turned over (target under 1%)";
  EXPECT_LE(w.bent_volume, expected.bent_volume) << what << ": bent-segment volume (target within 3%)";
  // Vertices inside the skin and self-intersecting pairs: no more than the file's own LBS in each
  // kind of pose (target), or, where that is missed, no more than the measure reached.
  for (const auto& [kind, lbs] : w.file_lbs) {
    const Contacts dffd = w.contacts.at(kind);
    const auto missed = expected.contacts_missed.find(kind);
    const Contacts allowed = missed == expected.contacts_missed.end() ? Contacts{} : missed->second;
    std::printf("%s %s: vertices inside the skin %ld (the file's LBS %ld), self-intersecting pairs %ld (%ld)\n", what.c_str(), kind.c_str(),
                dffd.inside, lbs.inside, dffd.pairs, lbs.pairs);
    EXPECT_LE(dffd.inside, std::max(lbs.inside, allowed.inside)) << what << " " << kind << ": vertices inside the skin (target: the file's LBS, " << lbs.inside << ")";
    EXPECT_LE(dffd.pairs, std::max(lbs.pairs, allowed.pairs)) << what << " " << kind << ": self-intersecting pairs (target: the file's LBS, " << lbs.pairs << ")";
  }
}

TEST(AutorigQualityTargets, FamilyHand) {
  const testing::FamilyHand& h = testing::metre_hand_down_y(HANDRIG_SOURCE_DIR);
  // Met on this 1,374-vertex hand: the fist turns 0.79% of its faces over (0.83% before the
  // thumb's lines and the inflation points' clearance followed the coarse skin; 1.08%, as the file's
  // own LBS, before the points came closer on coarse skin). Missed: the skin loses up to 13.3% of the
  // bent segments' volume (the middle MCP 90; quality/bent_volume.h), asserted at the best reached.
  // Against the file's own LBS (its blended weights): fewer self-intersecting pairs in every kind
  // of pose; more vertices inside the skin at the IP, an MCP and in the fist (28 against 15; 31
  // before the clearance followed the coarse skin, which took the MCP's from 5 to 8; target: the
  // file's LBS), asserted at the measure reached (one run).
  expect_targets(h.mesh, h.truth, h.tips, "", {0.01, 0.134, 0.001, 0.001, {{"IP 90", {2, 0}}, {"MCP 90", {8, 0}}, {"fist", {28, 0}}}}, "family",
                 testing::blended_weights(h));
}

/// The other members of the family, rigged from their true skeletons: other proportions, short
/// fingers, fingers spread or curled, a tucked thumb (metres, fingers along -y as the family's).
/// Met on all five: rigidity, none of the fist's faces turned over away from creases, crosstalk
/// beyond the webs (the tucked thumb's 0.003%; 0.047% before the thumb's lines followed the coarse
/// skin, 0.90% before the points came closer on coarse skin), the fist's faces turned over on three
/// (spread 0.71%, short fingers 0.96%, tucked thumb 0.67%).
/// Missed, asserted at the best reached (one run): the bent segments' volume on all (12.2% to
/// 16.9% lost, each at an MCP 90; quality/bent_volume.h), the fist's faces
/// turned over on two (proportioned 24 faces, 1.00%; curled 1.33%; 1.13% and 1.38% before the
/// thumb's lines and the inflation points' clearance followed the coarse skin), and on the short fingers the webs at ring and pinky MCP
/// 90 move up to 0.86% of the length more with the repair than without it (1.4% before). Against the
/// file's own LBS (its blended weights; target: no more than it in each kind of pose), the vertices
/// inside the skin and self-intersecting pairs asserted at the measure reached where missed (one
/// run): more vertices inside in the fist on all five (1 to 5 fewer than before the clearance
/// followed the coarse skin), more pairs there on the proportioned and spread hands, and more of
/// both in the curled hand's PIP, DIP and IP bends.
struct MemberCase {
  std::string name;
  testing::FamilyHand (*make)();
  Expected expected;
};

const std::array<double, 9> kDownY = {-0.01, 0, 0, 0, -0.01, 0, 0, 0, 0.01};

testing::FamilyHand down_y(testing::FamilyHand h) { return testing::transformed(h, kDownY, {0, 0, 0}, h.name); }

testing::FamilyHand posed(const testing::FamilyPose& pose, const std::string& name) {
  return down_y(testing::posed_family_hand(HANDRIG_SOURCE_DIR, 1200, pose, name));
}

class AutorigQualityTargetsMember : public ::testing::TestWithParam<MemberCase> {};

TEST_P(AutorigQualityTargetsMember, MeetsTheTargetsOrTheBestReached) {
  const testing::FamilyHand h = GetParam().make();
  expect_targets(h.mesh, h.truth, h.tips, "", GetParam().expected, GetParam().name, testing::blended_weights(h));
}

INSTANTIATE_TEST_SUITE_P(
    Family, AutorigQualityTargetsMember,
    ::testing::Values(
        MemberCase{"proportioned",
                   [] { return down_y(testing::proportioned_family_hand(HANDRIG_SOURCE_DIR, 1200, 1.25, 0.8)); },
                   {0.0101, 0.123, 0.001, 0.001, {{"IP 90", {3, 0}}, {"PIP 90", {1, 0}}, {"fist", {32, 101}}}}},
        MemberCase{"short_fingers",
                   [] { return down_y(testing::proportioned_family_hand(HANDRIG_SOURCE_DIR, 1200, 0.8, 0.8)); },
                   {0.01, 0.148, 0.001, 0.009, {{"IP 90", {2, 0}}, {"MCP 90", {7, 0}}, {"fist", {50, 0}}}}},
        MemberCase{"spread_fingers",
                   [] { return posed(testing::spread_fingers_pose(), "spread_fingers"); },
                   {0.01, 0.170, 0.001, 0.001, {{"IP 90", {2, 0}}, {"PIP 90", {1, 0}}, {"fist", {56, 191}}}}},
        MemberCase{"curled",
                   [] { return posed(testing::curled_fingers_pose(), "curled"); },
                   {0.0134, 0.171, 0.001, 0.001,
                    {{"DIP 90", {4, 14}}, {"IP 90", {6, 19}}, {"MCP 90", {29, 0}}, {"PIP 90", {37, 97}}, {"fist", {228, 0}}}}},
        MemberCase{"tucked_thumb",
                   [] { return posed(testing::tucked_thumb_pose(), "tucked_thumb"); },
                   {0.01, 0.125, 0.001, 0.001, {{"MCP 90", {47, 0}}, {"fist", {22, 0}}}}}),
    [](const auto& info) { return info.param.name; });

TEST(AutorigQualityTargets, BundledHandRingBendsAndFist) {
  // The bends that tore the webs, and the fist: every target met (the fist turns over 0.97%) but
  // the bent segments' volume: the skin loses 6.8% of it at the ring MCP 90 (the fans over the cut
  // segments' open ends read -0.8% before quality/bent_volume.h), asserted at the best reached.
  // The knuckle points (autorig --knuckles, rig/knuckle_points.h; off by default) take it to 5.95%.
  const Mesh mesh = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  expect_targets(mesh, hand_skeleton(default_hand_joints()), {}, "ring", {0.01, 0.069}, "bundled");
}

/// The fist's faces turned over and vertices inside the skin, split into its thumb's part (the
/// thumb's angles alone) and its fingers' part (the rest), DFFD and the file's LBS, on the
/// proportioned hand, where the whole fist misses both targets (24 faces, 1.00%, against 13; 32
/// vertices inside against 22). Each part turns more faces over than the file's LBS. In the whole
/// fist the faces turned over on the palm over the index metacarpal, beside the thumb, have the
/// thumb's points (its MCP line, points spawned over it) among their vertices' natural neighbours,
/// so the palm's skin there moves with the thumb though no finger bends it; the others lie on the
/// palm's side of the fingers' MCP creases. On the family hand the fingertips (rigid with their
/// bones in both) end up inside the palm's skin by the MCP creases, which the file's LBS pulls in
/// with the finger (about 3% of the hand's length by the little finger) and the DFFD leaves where
/// it was, or, by the index, pushes out with the thumb (as much). Asserted at the measures reached
/// (one run); the target is the file's LBS.
TEST(AutorigQualityTargets, ProportionedFistByThumbAndFingers) {
  const testing::FamilyHand h = down_y(testing::proportioned_family_hand(HANDRIG_SOURCE_DIR, 1200, 1.25, 0.8));
  const quality::MeasuredHand hand = quality::measured_hand(h.mesh, h.truth, h.tips);
  AutorigOptions options;
  options.tips = h.tips;
  const Rig rig = autorig(h.mesh, h.truth, "proportioned.glb", options);
  const RigDeformer deformer(rig, h.mesh.positions);
  const quality::VertexWeights file = quality::named_weights(testing::blended_weights(h), h.truth, h.mesh.vertex_count(), "proportioned");
  const PoseAngles fist = read_pose(std::string(HANDRIG_SOURCE_DIR) + "/assets/poses/fist.pose.json", rig.skeleton);
  struct Part {
    const char* name;
    const char* part;
    bool thumb;
    int faces, lbs_faces;
    long inside, lbs_inside;
  };
  for (const Part& part : {Part{"thumb", "thumb's", true, 13, 7, 0, 2}, Part{"fingers", "fingers'", false, 12, 6, 11, 7}}) {
    PoseAngles pose;
    for (const auto& [joint, dofs] : fist)
      if (joint.starts_with("thumb") == part.thumb) pose[joint] = dofs;
    const JointAngles angles = resolve_pose(rig.skeleton, pose, part.name).angles;
    const std::vector<Rigid> world = forward_kinematics(rig.skeleton, angles);
    const quality::PoseMeasures dffd = quality::measure_pose(hand, angles, world, deformer.pose(angles));
    const quality::PoseMeasures lbs = quality::measure_pose(hand, angles, world, quality::linear_blend(h.mesh.positions, file, world));
    std::printf("proportioned fist, the %s part: faces turned over %d (the file's LBS %d), vertices inside the skin %ld (%ld)\n", part.part,
                dffd.turned_over, lbs.turned_over, dffd.inside_vertices, lbs.inside_vertices);
    EXPECT_EQ(lbs.turned_over, part.lbs_faces) << part.name;
    EXPECT_EQ(lbs.inside_vertices, part.lbs_inside) << part.name;
    EXPECT_LE(dffd.turned_over, part.faces) << part.name << ": faces turned over (target: the file's LBS, " << lbs.turned_over << ")";
    EXPECT_LE(dffd.inside_vertices, std::max(part.inside, lbs.inside_vertices)) << part.name << ": vertices inside the skin";
  }
}

}  // namespace
}  // namespace handrig

namespace handrig {
namespace {

/// Per kind of pose, the worst bent-segment volume change (its sign kept) and where.
struct KindVolume {
  double change = 0;
  std::string digit;
};

std::map<std::string, KindVolume> bent_volumes(const Rig& rig, const quality::MeasuredHand& hand, std::span<const glm::dvec3> rest,
                                               std::map<std::string, quality::PoseMeasures>* worst = nullptr) {
  const RigDeformer deformer(rig, rest);
  std::vector<quality::QualityPose> poses = quality::single_bends(rig.skeleton, std::nullopt, "rig");
  poses.push_back({"fist", "", read_pose(std::string(HANDRIG_SOURCE_DIR) + "/assets/poses/fist.pose.json", rig.skeleton)});
  std::map<std::string, KindVolume> out;
  for (const quality::QualityPose& p : poses) {
    const JointAngles angles = resolve_pose(rig.skeleton, p.angles, p.kind).angles;
    const quality::PoseMeasures m = quality::measure_pose(hand, angles, forward_kinematics(rig.skeleton, angles), deformer.pose(angles));
    KindVolume& k = out[p.kind];
    if (std::abs(m.bent_volume) >= std::abs(k.change)) k = {m.bent_volume, p.digit};
    if (worst) {
      quality::PoseMeasures& w = (*worst)[p.kind];
      w.turned_over = std::max(w.turned_over, m.turned_over);
      w.turned_over_away = std::max(w.turned_over_away, m.turned_over_away);
      w.intersecting_pairs = std::max(w.intersecting_pairs, m.intersecting_pairs);
      w.inside_vertices = std::max(w.inside_vertices, m.inside_vertices);
    }
  }
  return out;
}

void print_calibration(const std::string& what, const AutorigResult& r) {
  for (const CalibratedJoint& j : r.calibration)
    for (const CalibratedAngle& a : j.angles)
      std::printf("%s %s %.0f: %+.2f%% -> %+.2f%% (factor %.3g, near faces turned %d -> %d)\n", what.c_str(), j.joint.c_str(), a.angle,
                  100 * a.before, 100 * a.after, a.factor, a.turned_before, a.turned_after);
}

void print_kinds(const std::string& what, const std::map<std::string, KindVolume>& v, const std::map<std::string, quality::PoseMeasures>& m) {
  for (const auto& [kind, k] : v)
    std::printf("%s %s: bent volume %+.2f%% (%s), faces turned %d (away %d), pairs %ld, inside %ld\n", what.c_str(), kind.c_str(), 100 * k.change,
                k.digit.c_str(), m.at(kind).turned_over, m.at(kind).turned_over_away, m.at(kind).intersecting_pairs, m.at(kind).inside_vertices);
}

/// The calibrated rig of `h` (knuckle points on: over the back of each MCP they hold the skin the
/// flexor side's point cannot), its calibration report, and the same rig uncalibrated.
struct Calibrated {
  Rig plain;
  AutorigResult calibrated;
};

Calibrated calibrated_rigs(const testing::FamilyHand& h) {
  AutorigOptions options;
  options.tips = h.tips;
  options.knuckle_reach = kKnuckleReach;
  Calibrated out{autorig(h.mesh, h.truth, h.name + ".glb", options), {}};
  options.calibrate_inflation = true;
  out.calibrated = autorig_with_report(h.mesh, h.truth, h.name + ".glb", options);
  return out;
}

TEST(AutorigInflationCalibration, FamilyHandMeasuresAsQualityAndKeepsMoreVolume) {
  const testing::FamilyHand& h = testing::metre_hand_down_y(HANDRIG_SOURCE_DIR);
  const quality::MeasuredHand hand = quality::measured_hand(h.mesh, h.truth, h.tips);
  AutorigOptions options;
  options.tips = h.tips;
  const Rig today = autorig(h.mesh, h.truth, "family.glb", options);
  const Calibrated c = calibrated_rigs(h);
  print_calibration("family", c.calibrated);
  ASSERT_FALSE(c.calibrated.calibration.empty());
  // What the calibration measured on the skin near each joint (the rest carried rigidly) is what
  // handrig quality measures on the whole posed skin, before and after.
  const RigDeformer plain(c.plain, h.mesh.positions), calibrated(c.calibrated.rig, h.mesh.positions);
  int joints = 0;
  for (const CalibratedJoint& j : c.calibrated.calibration) {
    ++joints;
    for (const CalibratedAngle& a : j.angles) {
      JointAngles angles = h.truth.rest_angles();
      angles[*c.plain.skeleton.find(j.joint)][0] = a.angle;
      const std::vector<Rigid> world = forward_kinematics(c.plain.skeleton, angles);
      const double before = quality::measure_pose(hand, angles, world, plain.pose(angles)).bent_volume;
      const double after = quality::measure_pose(hand, angles, world, calibrated.pose(angles)).bent_volume;
      EXPECT_NEAR(before, a.before, 1e-4) << j.joint << " " << a.angle;
      EXPECT_NEAR(after, a.after, 1e-4) << j.joint << " " << a.angle;
      EXPECT_LE(std::abs(a.after), std::abs(a.before) + 1e-12) << j.joint << " " << a.angle;
      EXPECT_LE(a.turned_after, a.turned_before) << j.joint << " " << a.angle;
    }
  }
  EXPECT_EQ(joints, 14);  // 5 MCPs, 4 PIPs, 4 DIPs, the IP
  std::map<std::string, quality::PoseMeasures> m0, m1;
  const auto before = bent_volumes(today, hand, h.mesh.positions, &m0), after = bent_volumes(c.calibrated.rig, hand, h.mesh.positions, &m1);
  print_kinds("family default", before, m0);
  print_kinds("family calibrated", after, m1);
  // Measured (one run): the MCP 90 from -13.3% (the middle's) to -9.5%, the fist -2.8% to -0.9%,
  // the IP -2.1% to -0.7%; the PIP 90 -4.2% to -3.8% and the DIP 90 -3.5% to -3.1% (the pinky's,
  // at the largest weight allowed). Target (within 3%) missed at the MCPs, PIPs and DIPs.
  EXPECT_LT(std::abs(after.at("MCP 90").change), 0.096);
  EXPECT_LT(std::abs(after.at("fist").change), 0.01);
  for (const auto& [kind, v] : after) {
    EXPECT_LE(std::abs(v.change), std::abs(before.at(kind).change) + 1e-9) << kind;
    EXPECT_EQ(m1.at(kind).turned_over_away, 0) << kind;
    EXPECT_LE(m1.at(kind).turned_over, m0.at(kind).turned_over + 1) << kind;
  }
}

}  // namespace
}  // namespace handrig

namespace handrig {
namespace {

TEST(AutorigInflationCalibration, BundledHand) {
  const Mesh mesh = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  const Skeleton skeleton = hand_skeleton(default_hand_joints());
  const quality::MeasuredHand hand = quality::measured_hand(mesh, skeleton, {});
  AutorigOptions options;
  const Rig plain = autorig(mesh, skeleton, "hand.obj", options);
  options.knuckle_reach = kKnuckleReach;
  options.calibrate_inflation = true;
  const AutorigResult calibrated = autorig_with_report(mesh, skeleton, "hand.obj", options);
  print_calibration("bundled", calibrated);
  std::map<std::string, quality::PoseMeasures> m0, m1;
  const auto before = bent_volumes(plain, hand, mesh.positions, &m0), after = bent_volumes(calibrated.rig, hand, mesh.positions, &m1);
  print_kinds("bundled default", before, m0);
  print_kinds("bundled calibrated", after, m1);
  // Measured (one run): the MCP 90 from -8.4% (the thumb's, at its limit of 60 degrees) to -7.6%
  // (the middle's from -6.2% to -5.3%), the fist from -0.9% to -0.15%; the PIPs, DIPs and the IP
  // were within 1% already and keep their curves. Target (within 3%) missed at the MCPs.
  EXPECT_LT(std::abs(after.at("MCP 90").change), 0.0765);
  EXPECT_LT(std::abs(after.at("fist").change), 0.005);
  const double faces = static_cast<double>(mesh.triangles.size());
  EXPECT_LE(m1.at("fist").turned_over, 0.01 * faces);
  for (const auto& [kind, v] : after) {
    EXPECT_LE(std::abs(v.change), std::abs(before.at(kind).change) + 1e-9) << kind;
    EXPECT_LE(m1.at(kind).turned_over_away, m0.at(kind).turned_over_away) << kind;
  }
}

}  // namespace
}  // namespace handrig

namespace handrig {
namespace {

/// The other members of the family (as AutorigQualityTargetsMember), calibrated against today's
/// default rig, the bound on the worst MCP 90 measured with the calibration (one run) and the faces
/// it may turn over away from creases in a kind of pose beyond today's rig (the spread hand's ring
/// MCP 90 turns one more).
struct CalibratedMember {
  std::string name;
  testing::FamilyHand (*make)();
  double mcp_bound;
  int away_extra = 0;
};

class AutorigInflationCalibrationMember : public ::testing::TestWithParam<CalibratedMember> {};

TEST_P(AutorigInflationCalibrationMember, KeepsMoreVolume) {
  const testing::FamilyHand h = GetParam().make();
  const quality::MeasuredHand hand = quality::measured_hand(h.mesh, h.truth, h.tips);
  AutorigOptions options;
  options.tips = h.tips;
  const Rig today = autorig(h.mesh, h.truth, h.name + ".glb", options);
  const Calibrated c = calibrated_rigs(h);
  std::map<std::string, quality::PoseMeasures> m0, m1;
  const auto before = bent_volumes(today, hand, h.mesh.positions, &m0), after = bent_volumes(c.calibrated.rig, hand, h.mesh.positions, &m1);
  print_kinds(GetParam().name + " default", before, m0);
  print_kinds(GetParam().name + " calibrated", after, m1);
  EXPECT_LT(std::abs(after.at("MCP 90").change), GetParam().mcp_bound);
  for (const auto& [kind, v] : after) {
    EXPECT_LE(std::abs(v.change), std::abs(before.at(kind).change) + 1e-9) << kind;
    EXPECT_LE(m1.at(kind).turned_over_away, m0.at(kind).turned_over_away + GetParam().away_extra) << kind;
  }
}

// Measured (one run), the worst MCP 90 from today's rig to the calibrated one: proportioned -12.2%
// to -10.9%, short fingers -14.7% to -9.7%, spread -16.9% to -15.1%, curled -16.9% to -14.6%,
// tucked thumb -12.4% to -9.1%. Target (within 3%) missed on all.
INSTANTIATE_TEST_SUITE_P(
    Family, AutorigInflationCalibrationMember,
    ::testing::Values(
        CalibratedMember{"proportioned", [] { return down_y(testing::proportioned_family_hand(HANDRIG_SOURCE_DIR, 1200, 1.25, 0.8)); }, 0.109},
        CalibratedMember{"short_fingers", [] { return down_y(testing::proportioned_family_hand(HANDRIG_SOURCE_DIR, 1200, 0.8, 0.8)); }, 0.098},
        CalibratedMember{"spread_fingers", [] { return posed(testing::spread_fingers_pose(), "spread_fingers"); }, 0.152, 1},
        CalibratedMember{"curled", [] { return posed(testing::curled_fingers_pose(), "curled"); }, 0.147},
        CalibratedMember{"tucked_thumb", [] { return posed(testing::tucked_thumb_pose(), "tucked_thumb"); }, 0.092}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace handrig
