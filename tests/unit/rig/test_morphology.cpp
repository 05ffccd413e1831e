// Morphology (src/rig/morphology.h) on the bundled hand: each parameter changes what it names and
// leaves the rest, and the new rig is a valid rig of the new mesh that poses.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dffd/error.h"
#include "dffd/finite.h"
#include "mesh/hand_generator.h"
#include "mesh/mesh_io.h"
#include "rig/autorig.h"
#include "rig/bone_layout.h"
#include "rig/hand_skeleton.h"
#include "rig/morphology.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"

namespace handrig {
namespace {

class Morph : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new Mesh(read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj"));
    rig_ = new Rig(autorig(*mesh_, hand_skeleton(default_hand_joints()), "hand.obj"));
  }
  static void TearDownTestSuite() {
    delete rig_;
    delete mesh_;
  }
  /// Largest displacement of the vertices whose bone belongs to joints named `prefix`*.
  static double moved(const Mesh& after, const std::string& prefix) {
    const BoneLayout bones = bone_layout(mesh_->positions, rig_->skeleton);
    double largest = 0;
    for (std::size_t v = 0; v < after.vertex_count(); ++v)
      if (bones.owner[v] >= 0 && rig_->skeleton.joint(bones.owner[v]).name.starts_with(prefix))
        largest = std::max(largest, glm::distance(after.positions[v], mesh_->positions[v]));
    return largest;
  }
  static double tip_reach(const Mesh& m, const Skeleton& s, const std::string& digit) {
    const glm::dvec3 base = s.joint(*s.find(digit + "_mcp")).center;
    const glm::dvec3 along = glm::normalize(s.joint(*s.find(digit + "_dip")).center - base);
    double reach = 0;
    for (const glm::dvec3& p : m.positions)
      if (glm::length(p - base - along * glm::dot(p - base, along)) < 0.9) reach = std::max(reach, glm::dot(p - base, along));
    return reach;
  }
  static Mesh* mesh_;
  static Rig* rig_;
};
Mesh* Morph::mesh_ = nullptr;
Rig* Morph::rig_ = nullptr;

TEST_F(Morph, FingerLengthStretchesThatFingerOnly) {
  const MorphResult r = morph(*rig_, *mesh_, {{"finger_length.middle", 1.2}});
  const double before = tip_reach(*mesh_, rig_->skeleton, "middle");
  const double after = tip_reach(r.mesh, r.rig.skeleton, "middle");
  EXPECT_NEAR(after / before, 1.2, 0.05);
  EXPECT_LT(moved(r.mesh, "pinky"), 0.05);
  EXPECT_LT(moved(r.mesh, "thumb"), 0.05);
  check_rig_mesh(r.rig, r.mesh, "new.rig.json");
  const RigDeformer posed(r.rig, r.mesh.positions);
  JointAngles a = r.rig.skeleton.rest_angles();
  a[*r.rig.skeleton.find("middle_pip")][0] = 60;
  for (const glm::dvec3& p : posed.pose(a)) ASSERT_TRUE(is_finite(p));
}

TEST_F(Morph, ThicknessScalesPalmToBack) {
  const MorphResult r = morph(*rig_, *mesh_, {{"hand_thickness", 1.25}});
  const auto thickness = [](const Mesh& m) {
    double lo = INFINITY, hi = -INFINITY;
    for (const glm::dvec3& p : m.positions)
      if (p.y > 4 && p.y < 7 && std::abs(p.x) < 1) lo = std::min(lo, p.z), hi = std::max(hi, p.z);
    return hi - lo;
  };
  EXPECT_NEAR(thickness(r.mesh) / thickness(*mesh_), 1.25, 0.08);
  check_rig_mesh(r.rig, r.mesh, "new.rig.json");
}

TEST_F(Morph, ThumbSpreadTurnsTheThumb) {
  const MorphResult r = morph(*rig_, *mesh_, {{"thumb_spread", 20}});
  const Skeleton& s = rig_->skeleton;
  const glm::dvec3 c = s.joint(*s.find("thumb_cmc")).center;
  const glm::dvec3 before = s.joint(*s.find("thumb_ip")).center - c;
  const glm::dvec3 after = r.rig.skeleton.joint(*s.find("thumb_ip")).center - c;
  EXPECT_NEAR(std::acos(glm::dot(before, after) / (glm::length(before) * glm::length(after))) * 180 / 3.14159265358979, 20, 0.5);
  EXPECT_GT(moved(r.mesh, "thumb"), 1.0);
  EXPECT_LT(moved(r.mesh, "pinky"), 0.05);
  check_rig_mesh(r.rig, r.mesh, "new.rig.json");
}

TEST_F(Morph, RejectsUnknownParametersAndBadValues) {
  EXPECT_THROW(morph(*rig_, *mesh_, {{"finger_length.toe", 1.2}}), InputError);
  EXPECT_THROW(morph(*rig_, *mesh_, {{"hand_thickness", 0}}), InputError);
  EXPECT_THROW(morph(*rig_, *mesh_, {{"thumb_spread", 90}}), InputError);
}

}  // namespace
}  // namespace handrig
