// Hands nobody tuned the rig for (tests/support/hand_family.h), made from the bundled hand,
// written as skinned glTF (and FBX through Assimp), read back, rigged from the file's skeleton and
// by the default fit, and posed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>

#include "exchange/hand_import.h"
#include "exchange/mesh_formats.h"
#include "mesh/mesh_io.h"
#include "mesh/vertex_weld.h"
#include "rig/autorig.h"
#include "rig/bone_layout.h"
#include "rig/default_skeleton_fit.h"
#include "rig/knuckle_frame.h"
#include "rig/morphology.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "support/hand_family.h"
#include "support/temp_dir.h"

namespace handrig {
namespace {

using testing::FamilyHand;

constexpr int kVertices = 1200;

std::array<double, 9> scaled(const std::array<double, 9>& m, double s) {
  std::array<double, 9> r = m;
  for (double& x : r) x *= s;
  return r;
}
std::array<double, 9> product(const std::array<double, 9>& a, const std::array<double, 9>& b) {
  std::array<double, 9> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return r;
}
// Fingers along -Y in metres (turned 180 degrees about z), as the third-party hand.
const std::array<double, 9> kDownY = {-0.01, 0, 0, 0, -0.01, 0, 0, 0, 0.01};
const std::array<double, 9> kMirrorX = {-1, 0, 0, 0, 1, 0, 0, 0, 1};
const std::array<double, 9> kRotX90 = {1, 0, 0, 0, 0, -1, 0, 1, 0};
const std::array<double, 9> kRotZ90 = {0, -1, 0, 1, 0, 0, 0, 0, 1};

double angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / std::numbers::pi;
}

/// The bundled hand posed (thumb spread) or morphed (long fingers) before decimation.
FamilyHand base_hand(const std::string& variant) {
  static const FamilyHand plain = testing::bundled_family_hand(HANDRIG_SOURCE_DIR, kVertices);
  if (variant == "plain") return plain;
  const Rig rig = read_rig(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json");
  const Mesh full = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  FamilyHand hand;
  hand.name = variant;
  Mesh rest = full;
  Skeleton skeleton = rig.skeleton;
  std::map<std::string, glm::dvec3> tips = plain.tips;
  if (variant == "thumb_spread") {
    JointAngles angles = rig.skeleton.rest_angles();
    const int cmc = *rig.skeleton.find("thumb_cmc");
    angles[cmc][*rig.skeleton.find_dof(cmc, "abduct")] = 35;
    const RigDeformer deformer(rig, full.positions);
    rest.positions = deformer.pose(angles);
    const std::vector<Rigid> fk = forward_kinematics(rig.skeleton, angles);
    std::vector<Joint> joints = rig.skeleton.joints();
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const int p = joints[j].parent;
      if (p < 0) continue;
      joints[j].center = fk[p](joints[j].center);
      for (Dof& d : joints[j].dofs) d.axis = fk[p].rotation * d.axis;
    }
    skeleton = Skeleton(joints);
    tips["thumb_tip"] = fk[*rig.skeleton.find("thumb_ip")](tips["thumb_tip"]);
  } else if (variant == "long_fingers") {
    MorphParameters parameters;
    for (const char* f : {"index", "middle", "ring", "pinky"}) parameters[std::string("finger_length.") + f] = 1.2;
    const MorphResult morphed = morph(rig, full, parameters);
    rest = morphed.mesh;
    skeleton = morphed.rig.skeleton;
    for (const char* f : {"index", "middle", "ring", "pinky"}) {
      const std::string dip = std::string(f) + "_dip", tip = std::string(f) + "_tip", mcp = std::string(f) + "_mcp";
      const glm::dvec3 old_mcp = rig.skeleton.joint(*rig.skeleton.find(mcp)).center;
      const glm::dvec3 new_mcp = skeleton.joint(*skeleton.find(mcp)).center;
      tips[tip] = new_mcp + (plain.tips.at(tip) - old_mcp) * 1.2;
    }
  }
  hand.truth = skeleton;
  hand.tips = tips;
  hand.mesh = testing::with_uv_seams(testing::decimated(rest, kVertices), {0, 0, 1});
  hand.length = glm::distance(tips.at("middle_tip"), skeleton.joint(*skeleton.find("wrist")).center);
  return hand;
}

struct Case {
  std::string name;
  std::string base;
  std::array<double, 9> m;
  bool open = false;
  /// The default fit's worst joint as measured, share of the hand's length, with a little room: a
  /// regression bound within the 4%.
  double fit_bound = 0.04;
};

class HandFamily : public testing::TempDirTest, public ::testing::WithParamInterface<Case> {
 protected:
  static void SetUpTestSuite() { exchange::register_exchange_formats(); }

  FamilyHand hand() const {
    const Case& c = GetParam();
    FamilyHand h = testing::transformed(base_hand(c.base), c.m, {0.01, -0.02, 0.03}, c.name);
    if (c.open) h = testing::without_wrist_cap(h, 0.03);
    return h;
  }
};

/// The joints and flex axes of `got` against the truth: within 4% of the hand's length and 15 degrees.
/// Prints the worst joint and the worst flex axis (the figures README and reports quote).
void expect_close_skeleton(const Skeleton& got, const FamilyHand& hand, const std::string& what) {
  double worst_joint = 0, worst_axis = 0;
  std::string worst_joint_name, worst_axis_name;
  for (const Joint& truth : hand.truth.joints()) {
    const std::optional<int> j = got.find(truth.name);
    ASSERT_TRUE(j) << what << ": no " << truth.name;
    const Joint& joint = got.joint(*j);
    if (const double e = glm::distance(joint.center, truth.center) / hand.length * 100; e > worst_joint) worst_joint = e, worst_joint_name = truth.name;
    if (!joint.dofs.empty() && !truth.dofs.empty())
      if (const double e = angle_deg(joint.dofs[0].axis, truth.dofs[0].axis); e > worst_axis) worst_axis = e, worst_axis_name = truth.name;
    EXPECT_LE(glm::distance(joint.center, truth.center), 0.04 * hand.length) << what << ": " << truth.name << " is "
                                                                         << glm::distance(joint.center, truth.center) / hand.length * 100
                                                                         << "% of the hand's length away";
    ASSERT_EQ(joint.dofs.size(), truth.dofs.size()) << truth.name;
    EXPECT_LE(angle_deg(joint.dofs[0].axis, truth.dofs[0].axis), 15.0) << what << ": " << truth.name << "'s flex axis";
  }
  std::cout << std::fixed << std::setprecision(1) << what << ": worst joint " << worst_joint << "% of the hand's length ("
            << worst_joint_name << "), worst flex axis " << worst_axis << " deg (" << worst_axis_name << ")\n" << std::defaultfloat << std::setprecision(6);
}

/// Poses `rig` over the file's vertices: every vertex finite, every seam copy equal to its first
/// copy bit for bit, and a bent index curling towards the palm.
void expect_poses(const Rig& rig, const Mesh& mesh, bool left, const std::string& what) {
  ASSERT_GT(weld_equal_positions(mesh.positions).copies(), 0u);
  const std::vector<testing::PoseCheck> checks = testing::check_poses(rig, mesh);
  for (const testing::PoseCheck& c : checks) {
    EXPECT_EQ(c.non_finite, 0u) << what << ", " << c.name << ": non-finite vertices";
    EXPECT_EQ(c.seams_open, 0u) << what << ", " << c.name << ": seam copies apart";
  }
  const Skeleton& s = rig.skeleton;
  // The bent index's tip moves towards the palm.
  std::map<std::string, glm::dvec3> centres;
  for (const Joint& j : s.joints()) centres[j.name] = j.center;
  const glm::dvec3 palmar = -knuckle_frame(centres, left).back;
  const std::vector<glm::dvec3>& posed = checks[0].posed;  // index PIP 90
  const glm::dvec3 dip = centres.at("index_dip"), pipc = centres.at("index_pip");
  double moved = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (glm::dot(mesh.positions[v] - dip, glm::normalize(dip - pipc)) > 0) moved += glm::dot(posed[v] - mesh.positions[v], palmar);
  EXPECT_GT(moved, 0) << what << ": index PIP 90 does not curl towards the palm";
}

TEST_P(HandFamily, RiggedFromTheFilesSkeleton) {
  const FamilyHand h = hand();
  const std::string file = path(h.name + ".glb");
  testing::write_skinned_gltf(file, h, testing::webxr_name);

  const MeshFile read = read_mesh_file(file);
  EXPECT_EQ(read.mesh.vertex_count(), h.mesh.vertex_count());
  EXPECT_EQ(read.info.units, "m");
  EXPECT_EQ(read.info.joints.size(), h.truth.size() + h.tips.size());

  const exchange::ImportedHand from_file = exchange::import_hand(file, {});
  EXPECT_EQ(from_file.left, h.left) << h.name;
  expect_close_skeleton(from_file.skeleton, h, h.name + " (file's skeleton)");
  AutorigOptions options;
  options.tips = from_file.tips;
  EXPECT_EQ(options.tips.size(), 5u);
  const Rig rig = autorig(from_file.mesh, from_file.skeleton, file, options);
  for (const Joint& j : rig.skeleton.joints()) {  // the file's names kept for the export
    if (j.name.find("_cmc") == std::string::npos || j.name == "thumb_cmc") {
      EXPECT_EQ(j.source_name, testing::webxr_name(j.name)) << j.name;
    }
  }
  check_rig_mesh(rig, from_file.mesh, "rig");
  expect_poses(rig, from_file.mesh, from_file.left, h.name + " (file's skeleton)");
}

/// The default fit (no skeleton in the file used), the spread thumb included.
class HandFamilyFit : public HandFamily {};

TEST_P(HandFamilyFit, RiggedByTheDefaultFit) {
  const FamilyHand h = hand();
  const std::string file = path(h.name + ".glb");
  testing::write_skinned_gltf(file, h, testing::webxr_name);
  exchange::HandImportOptions fit;
  fit.fit = true;
  const exchange::ImportedHand fitted = exchange::import_hand(file, fit);
  EXPECT_EQ(fitted.left, h.left) << h.name << " (fitted)";
  expect_close_skeleton(fitted.skeleton, h, h.name + " (default fit)");
  for (const Joint& truth : h.truth.joints())
    EXPECT_LE(glm::distance(fitted.skeleton.joint(*fitted.skeleton.find(truth.name)).center, truth.center), GetParam().fit_bound * h.length)
        << h.name << ": " << truth.name;
  std::cout << h.name << " (default fit):" << std::fixed << std::setprecision(2);
  for (const char* name : {"thumb_cmc", "thumb_mcp", "pinky_mcp", "pinky_pip", "pinky_dip"})
    std::cout << " " << name << " "
              << 100 * glm::distance(fitted.skeleton.joint(*fitted.skeleton.find(name)).center, h.truth.joint(*h.truth.find(name)).center) / h.length
              << "%";
  std::cout << " of the hand's length\n" << std::defaultfloat << std::setprecision(6);
  const Rig rig = autorig(fitted.mesh, fitted.skeleton, file);
  expect_poses(rig, fitted.mesh, fitted.left, h.name + " (default fit)");
}

INSTANTIATE_TEST_SUITE_P(
    Hands, HandFamily,
    ::testing::Values(Case{"right_m_down_y", "plain", kDownY}, Case{"left", "plain", product(kMirrorX, kDownY)},
                      Case{"thumb_spread", "thumb_spread", kDownY}, Case{"long_fingers", "long_fingers", kDownY},
                      Case{"rotated", "plain", product(kRotZ90, scaled(kRotX90, 0.01))},
                      Case{"open_wrist", "plain", kDownY, true}),
    [](const auto& info) { return info.param.name; });

INSTANTIATE_TEST_SUITE_P(
    Hands, HandFamilyFit,
    ::testing::Values(Case{"right_m_down_y", "plain", kDownY, false, 0.012}, Case{"left", "plain", product(kMirrorX, kDownY), false, 0.012},
                      Case{"thumb_spread", "thumb_spread", kDownY, false, 0.015},
                      Case{"long_fingers", "long_fingers", kDownY, false, 0.015},
                      Case{"rotated", "plain", product(kRotZ90, scaled(kRotX90, 0.01)), false, 0.012},
                      Case{"open_wrist", "plain", kDownY, true, 0.012}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace handrig

namespace handrig {
namespace {

class HandFamilyFiles : public testing::TempDirTest {
 protected:
  static void SetUpTestSuite() { exchange::register_exchange_formats(); }
  static FamilyHand down_y() { return testing::transformed(base_hand("plain"), kDownY, {0, 0, 0}, "down_y"); }
};

std::string mixamo_right(const std::string& joint) { return testing::mixamo_name(joint, false); }

TEST_F(HandFamilyFiles, FbxWithMixamoNamesThroughAssimp) {
  const FamilyHand h = down_y();
  const std::string glb = path("mixamo.glb");
  testing::write_skinned_gltf(glb, h, mixamo_right);
  // Assimp 5.2 exports binary FBX ("fbx") that its own importer refuses ("FBX-Tokenize ... block
  // offset is out of range"); its ASCII FBX ("fbxa") reads back.
  ASSERT_THAT(testing::assimp_export_formats(), ::testing::HasSubstr("fbxa"));
  const std::string fbx = path("mixamo.fbx");
  ASSERT_TRUE(testing::convert_with_assimp(glb, fbx, "fbxa", {}));
  const MeshFile file = read_mesh_file(fbx);
  EXPECT_EQ(file.mesh.face_count(), h.mesh.face_count());
  const exchange::ImportedHand hand = exchange::import_hand(fbx, {});
  EXPECT_FALSE(hand.left);
  expect_close_skeleton(hand.skeleton, h, "FBX, Mixamo names");
  const Rig rig = autorig(hand.mesh, hand.skeleton, fbx);
  EXPECT_EQ(rig.skeleton.joint(*rig.skeleton.find("index_mcp")).source_name, mixamo_right("index_mcp"));
  expect_poses(rig, hand.mesh, false, "FBX, Mixamo names");
}

TEST_F(HandFamilyFiles, TheOrderOfTheFilesJointsDoesNotChangeTheRig) {
  const FamilyHand h = down_y();
  std::vector<std::string> order;
  for (const Joint& j : h.truth.joints()) order.push_back(j.name);
  for (const auto& [k, p] : h.tips) order.push_back(k);
  testing::write_skinned_gltf(path("a.glb"), h, testing::webxr_name, order);
  std::reverse(order.begin(), order.end());
  std::rotate(order.begin(), order.begin() + 7, order.end());
  testing::write_skinned_gltf(path("b.glb"), h, testing::webxr_name, order);
  const exchange::ImportedHand a = exchange::import_hand(path("a.glb"), {}), b = exchange::import_hand(path("b.glb"), {});
  EXPECT_NE(a.info.joints.front().name, b.info.joints.front().name);
  EXPECT_EQ(rig_text(autorig(a.mesh, a.skeleton, "hand.glb")), rig_text(autorig(b.mesh, b.skeleton, "hand.glb")));
}

/// Nothing in the auto-rig is an absolute length: the same hand in centimetres, in metres (x 0.01)
/// and in inches (/ 2.54), each coordinate rounded, gives the same rig up to scale: the same points,
/// of the same kinds on the same vertices, at positions equal up to the rounding of the coordinates,
/// and the same wrinkles. (A place beyond a joint, as near to the bone into it as to the bone out
/// of it, once went to one bone in cm and the other in m: 955 points against 956.)
TEST_F(HandFamilyFiles, TheSameHandInCentimetresMetresAndInchesGivesTheSameRigUpToScale) {
  const FamilyHand cm = testing::transformed(base_hand("plain"), {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}, "cm");
  const Rig a = autorig(cm.mesh, cm.truth, "cm.obj");
  for (const double k : {0.01, 1 / 2.54}) {
    const FamilyHand other = testing::transformed(base_hand("plain"), {k, 0, 0, 0, k, 0, 0, 0, k}, {0, 0, 0}, "scaled");
    const Rig b = autorig(other.mesh, other.truth, "scaled.obj");
    for (std::size_t i = 0; i < std::min(a.points.size(), b.points.size()); ++i)
      if (a.points[i].kind != b.points[i].kind || glm::distance(a.points[i].position * k, b.points[i].position) > 1e-9 * other.length) {
        ADD_FAILURE() << "x " << k << ": first point that differs: " << i << " of " << a.points.size() << " and " << b.points.size()
                      << ": kinds " << static_cast<int>(a.points[i].kind) << ", " << static_cast<int>(b.points[i].kind) << "; triangles "
                      << a.points[i].triangle.value_or(-1) << ", " << b.points[i].triangle.value_or(-1);
        break;
      }
    ASSERT_EQ(a.points.size(), b.points.size()) << "x " << k;
    std::size_t kinds_differ = 0;
    double worst = 0;
    for (std::size_t i = 0; i < a.points.size(); ++i) {
      kinds_differ += a.points[i].kind != b.points[i].kind || a.points[i].vertex != b.points[i].vertex;
      worst = std::max(worst, glm::distance(a.points[i].position * k, b.points[i].position));
    }
    EXPECT_EQ(kinds_differ, 0u) << "x " << k;
    EXPECT_LE(worst, 1e-12 * other.length) << "x " << k;
    std::cout << "x " << k << ": " << b.points.size() << " points as in cm, the worst " << std::scientific << std::setprecision(2)
              << worst / other.length << " of the hand's length from the cm rig's scaled\n" << std::defaultfloat;
    ASSERT_EQ(a.wrinkles.size(), b.wrinkles.size());
    for (std::size_t w = 0; w < a.wrinkles.size(); ++w) EXPECT_EQ(a.wrinkles[w].influenced_points, b.wrinkles[w].influenced_points) << "x " << k;
  }
}

}  // namespace
}  // namespace handrig

namespace handrig {
namespace {

TEST(DefaultSkeletonFitTips, TheBundledTipsAreTheAssetsTips) {
  const FamilyHand h = base_hand("plain");
  const char* names[] = {"thumb_tip", "index_tip", "middle_tip", "ring_tip", "pinky_tip"};
  std::ostringstream expected;
  expected << std::setprecision(17) << "update kBundledTips in default_skeleton_fit.cpp to\n{{";
  bool same = true;
  for (int d = 0; d < 5; ++d) {
    const glm::dvec3 t = h.tips.at(names[d]);
    same = same && glm::distance(t, kBundledTips[d]) < 1e-9;
    expected << (d ? ", " : "") << "{" << t.x << ", " << t.y << ", " << t.z << "}";
  }
  expected << "}}";
  EXPECT_TRUE(same) << expected.str();
  const Mesh full = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  const double width = palm_width(full, read_rig(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json").skeleton, kBundledTips, kBundledHandFrame.y);
  EXPECT_NEAR(width, kBundledPalmWidth, 1e-9) << std::setprecision(17) << "update kBundledPalmWidth to " << width;
  const glm::dvec3 middle = wrist_end_middle(full, kBundledHandFrame);
  EXPECT_LT(glm::distance(middle, kBundledWristEndMiddle), 1e-9) << std::setprecision(17) << "update kBundledWristEndMiddle to {"
                                                                 << middle.x << ", " << middle.y << ", " << middle.z << "}";
}

}  // namespace
}  // namespace handrig

namespace handrig {
namespace {

TEST(FileTips, AFilesTipJointEndsItsDigitsLastBone) {
  const FamilyHand h = base_hand("plain");
  // A tip short of the skin's end: the bone ends at it, not where the skin search would end it.
  std::map<std::string, glm::dvec3> tips = h.tips;
  const glm::dvec3 dip = h.truth.joint(*h.truth.find("index_dip")).center;
  tips["index_tip"] = dip + (tips["index_tip"] - dip) * 0.9;
  const BoneLayout with = bone_layout(h.mesh.positions, h.truth, tips);
  const BoneLayout without = bone_layout(h.mesh.positions, h.truth);
  const int j = *h.truth.find("index_dip");
  EXPECT_EQ(with.tips[j], tips["index_tip"]);
  EXPECT_GT(glm::distance(without.tips[j], tips["index_tip"]), 0.05 * glm::distance(dip, tips["index_tip"]));
}

}  // namespace
}  // namespace handrig
