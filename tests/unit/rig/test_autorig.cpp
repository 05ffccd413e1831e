// The auto-rig (src/rig/autorig.h) and the default skeleton's fit (default_skeleton_fit.h) on the
// bundled hand (assets/hand.obj with the default skeleton of hand_generator.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "dffd/error.h"
#include "dffd/finite.h"
#include "mesh/hand_generator.h"
#include "mesh/mesh_io.h"
#include "mesh/normals.h"
#include "mesh/primitives.h"
#include "rig/autorig.h"
#include "rig/default_skeleton_fit.h"
#include "rig/hand_skeleton.h"
#include "rig/posing.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "rig/skeleton_file.h"

namespace handrig {
namespace {

const std::string kAssets = std::string(HANDRIG_SOURCE_DIR) + "/assets/";

class BundledHand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new Mesh(read_mesh(kAssets + "hand.obj"));
    skeleton_ = new Skeleton(hand_skeleton(default_hand_joints()));
    rig_ = new Rig(autorig(*mesh_, *skeleton_, "hand.obj"));
  }
  static void TearDownTestSuite() {
    delete rig_;
    delete skeleton_;
    delete mesh_;
  }
  static Mesh* mesh_;
  static Skeleton* skeleton_;
  static Rig* rig_;
};
Mesh* BundledHand::mesh_ = nullptr;
Skeleton* BundledHand::skeleton_ = nullptr;
Rig* BundledHand::rig_ = nullptr;

TEST_F(BundledHand, EveryBendingJointHasAWrinkleOfTheRightShape) {
  const Rig& rig = *rig_;
  EXPECT_EQ(rig.wrinkles.size(), 20u);
  for (const Wrinkle& w : rig.wrinkles) {
    SCOPED_TRACE(w.name);
    if (w.name.ends_with("_cmc") && w.name != "thumb_cmc") {
      EXPECT_TRUE(w.wrinkle_points.empty());
      EXPECT_EQ(w.axis_from, "wrist");
    } else {
      EXPECT_GE(w.wrinkle_points.size(), 3u);
      ASSERT_TRUE(w.axis_points);
      const bool open = w.name.ends_with("_mcp") && w.name != "thumb_mcp";
      EXPECT_EQ(w.closed, !(open || w.name == "thumb_cmc"));
    }
    EXPECT_FALSE(w.influenced_points.empty());
    const bool inflates = w.name.ends_with("_pip") || w.name.ends_with("_dip") || w.name.ends_with("_mcp") || w.name == "thumb_ip";
    EXPECT_EQ(w.inflation_point.has_value(), inflates);
  }
  // The thenar line keeps the back of the hand smooth: standard points there, constraint points elsewhere.
  const Wrinkle& thenar = rig.wrinkles[*rig.wrinkle_index("thumb_cmc")];
  int standard = 0, constraint = 0;
  for (const int id : thenar.wrinkle_points) ++(rig.points[*rig.point_index(id)].kind == PointKind::Standard ? standard : constraint);
  EXPECT_GT(standard, 0);
  EXPECT_GT(constraint, 0);
}

TEST_F(BundledHand, ValidatesWithoutWarningsAndMetacarpalsSharePoints) {
  check_rig_mesh(*rig_, *mesh_, "hand.rig.json");
  const Rig back = parse_rig(rig_text(*rig_), kAssets + "hand.rig.json");
  EXPECT_TRUE(back == *rig_);
  const PointMotions motions = assign_point_motions(*rig_);
  EXPECT_THAT(motions.warnings, ::testing::IsEmpty());
  const int shared = static_cast<int>(std::count_if(motions.motions.begin(), motions.motions.end(),
                                                    [](const PointMotion& m) { return m.joints.size() > 1; }));
  EXPECT_GT(shared, 0);
}

TEST_F(BundledHand, APipBendMovesItsFingerAndLeavesTheForearm) {
  const RigDeformer deformer(*rig_, mesh_->positions);
  JointAngles a = skeleton_->rest_angles();
  a[*skeleton_->find("index_pip")][0] = 90;
  const std::vector<glm::dvec3> posed = deformer.pose(a);
  double tip = 0;
  for (std::size_t v = 0; v < posed.size(); ++v) {
    ASSERT_TRUE(is_finite(posed[v]));
    if (mesh_->positions[v].y < 0.5) {
      EXPECT_NEAR(glm::distance(posed[v], mesh_->positions[v]), 0, 1e-9);
    }
    tip = std::max(tip, glm::distance(posed[v], mesh_->positions[v]));
  }
  EXPECT_GT(tip, 3.0);  // the index's middle and distal phalanges (about 4.5 cm) swing through 90 degrees
}

// The inflation point's weight rises with the bend and pulls the flexor skin under it out: a pad of
// a millimetre or more, with nothing pulled in.
TEST_F(BundledHand, APipBendsInflationBulgesTheFlexorSkinOut) {
  Rig plain = *rig_;
  for (Wrinkle& w : plain.wrinkles) w.inflation_curve.clear();
  const RigDeformer inflated(*rig_, mesh_->positions), flat(plain, mesh_->positions);
  JointAngles a = skeleton_->rest_angles();
  a[*skeleton_->find("middle_pip")][0] = 90;
  const std::vector<glm::dvec3> with = inflated.pose(a), without = flat.pose(a);
  const std::vector<glm::dvec3> normals = vertex_normals(without, mesh_->triangles);
  double out = 0, in = 0;
  for (std::size_t v = 0; v < with.size(); ++v) {
    const double along = glm::dot(with[v] - without[v], normals[v]);
    out = std::max(out, along);
    in = std::min(in, along);
  }
  EXPECT_GT(out, 0.1);   // cm
  EXPECT_GT(in, -0.025);  // cm
}

TEST_F(BundledHand, IsDeterministicAndEqualsTheCommittedAssets) {
  EXPECT_EQ(rig_text(autorig(*mesh_, *skeleton_, "hand.obj")), rig_text(*rig_));
  // assets/hand.rig.json and hand.skeleton.json are what the README's commands make.
  const auto text = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  EXPECT_EQ(text(kAssets + "hand.rig.json"), rig_text(*rig_));
  EXPECT_EQ(text(kAssets + "hand.skeleton.json"), skeleton_text(*skeleton_));
}

TEST(DefaultSkeletonFit, FindsTheSkeletonOfAMovedTurnedScaledHand) {
  Mesh mesh = read_mesh(kAssets + "hand.obj");
  const Skeleton reference = hand_skeleton(default_hand_joints());
  const glm::dmat3 turn = axis_rotation(glm::normalize(glm::dvec3{0.3, 1, -0.5}), 70);
  const glm::dvec3 shift{5, -3, 12};
  const double scale = 1.3;
  for (glm::dvec3& p : mesh.positions) p = turn * p * scale + shift;
  const Skeleton fitted = fit_default_skeleton(mesh, "moved.obj");
  ASSERT_EQ(fitted.size(), reference.size());
  for (std::size_t j = 0; j < fitted.size(); ++j) {
    SCOPED_TRACE(fitted.joint(j).name);
    const glm::dvec3 expected = turn * reference.joint(j).center * scale + shift;
    EXPECT_LT(glm::distance(fitted.joint(j).center, expected), 0.08 * 19 * scale);
    EXPECT_GT(glm::dot(fitted.joint(j).dofs[0].axis, turn * reference.joint(j).dofs[0].axis), 0.95);
  }
}

TEST(DefaultSkeletonFit, TheBundledFrameIsTheAssetsFrame) {
  const HandFrame f = hand_frame(read_mesh(kAssets + "hand.obj"), "hand.obj");
  const HandFrame& k = kBundledHandFrame;
  const auto same = [](const glm::dvec3& a, const glm::dvec3& b) { return glm::distance(a, b) < 1e-6; };
  EXPECT_TRUE(same(f.centre, k.centre) && same(f.x, k.x) && same(f.y, k.y) && same(f.z, k.z) && std::abs(f.length - k.length) < 1e-6 &&
              std::abs(f.wrist_end - k.wrist_end) < 1e-6)
      << std::setprecision(17) << "update kBundledHandFrame in default_skeleton_fit.cpp to\n{{" << f.centre.x << ", " << f.centre.y << ", "
      << f.centre.z << "}, {" << f.x.x << ", " << f.x.y << ", " << f.x.z << "}, {" << f.y.x << ", " << f.y.y << ", " << f.y.z
      << "}, {" << f.z.x << ", " << f.z.y << ", " << f.z.z << "}, " << f.length << ", " << f.wrist_end << "}";
}

TEST(DefaultSkeletonFit, SaysItCannotForAShapeThatIsNoHand) {
  try {
    fit_default_skeleton(make_capsule(1, 8, 8, 16, 24), "tube.obj");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), ::testing::StartsWith("tube.obj: cannot fit the default hand skeleton"));
  }
}

}  // namespace
}  // namespace handrig
