// The layers of control points between neighbouring digits (src/rig/digit_gap_layers.h) on the
// bundled hand, and what they are for: bending one finger leaves the other fingers still.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "mesh/mesh_io.h"
#include "mesh/mesh_queries.h"
#include "mesh/normals.h"
#include "rig/autorig.h"
#include "rig/digit_gap_layers.h"
#include "rig/hand_skeleton.h"
#include "rig/rig_deformer.h"

namespace handrig {
namespace {

const std::string kAssets = std::string(HANDRIG_SOURCE_DIR) + "/assets/";

class GapLayers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new Mesh(read_mesh(kAssets + "hand.obj"));
    skeleton_ = new Skeleton(hand_skeleton(default_hand_joints()));
  }
  static void TearDownTestSuite() {
    delete skeleton_;
    delete mesh_;
  }
  static Mesh* mesh_;
  static Skeleton* skeleton_;
};
Mesh* GapLayers::mesh_ = nullptr;
Skeleton* GapLayers::skeleton_ = nullptr;

TEST_F(GapLayers, SitBetweenTheDigitsAtTheIntendedFractionOfTheGapOutsideTheSkin) {
  const BoneLayout bones = bone_layout(mesh_->positions, *skeleton_);
  const std::vector<int> digit = vertex_digits(*skeleton_, bones);
  const double reach = 1.6;
  const DigitGaps gaps = digit_gaps(mesh_->positions, digit, reach);
  const GapLayerOptions options{0.4, 0.4, reach, 0.05, 0.2};
  const std::vector<GapLayerPoint> layers =
      digit_gap_layers(*mesh_, vertex_normals(mesh_->positions, mesh_->triangles), bones, digit, gaps, options);
  ASSERT_GT(layers.size(), 300u);
  const MeshInsideTest inside(*mesh_);
  std::map<int, int> per_digit;
  for (const GapLayerPoint& g : layers) {
    ASSERT_GE(g.joint, 0);
    const int mine = digit[std::find(bones.owner.begin(), bones.owner.end(), g.joint) - bones.owner.begin()];
    ++per_digit[mine];
    double own = INFINITY, other = INFINITY;
    for (std::size_t v = 0; v < mesh_->vertex_count(); ++v) {
      if (digit[v] < 0) continue;
      double& d = digit[v] == mine ? own : other;
      d = std::min(d, glm::distance(g.position, mesh_->positions[v]));
    }
    EXPECT_FALSE(inside.contains(g.position));
    EXPECT_LT(g.gap, reach);
    EXPECT_LT(own, other);  // on its own digit's side of the gap
    // Nearest skin vertices, not the surface: a little slack for the mesh's edge length.
    EXPECT_LT(own, options.fraction * g.gap + 0.05);
    EXPECT_GT(other, (1 - options.fraction) * g.gap - 0.15);
  }
  // All four fingers have skin facing a neighbour; the thumb may not.
  EXPECT_GE(per_digit.size(), 4u);
  for (std::size_t a = 0; a < layers.size(); ++a)
    for (std::size_t b = a + 1; b < layers.size(); ++b)
      if (layers[a].joint == layers[b].joint) {
        EXPECT_GE(glm::distance(layers[a].position, layers[b].position), options.spacing * std::min(layers[a].gap, layers[b].gap) - 1e-9);
      }
}

TEST_F(GapLayers, BendingTheMiddleFingerLeavesTheOtherFingersStill) {
  const RigDeformer deformer(autorig(*mesh_, *skeleton_, "hand.obj"), mesh_->positions);
  const BoneLayout bones = bone_layout(mesh_->positions, *skeleton_);
  const double length = 18;
  for (const char* bent : {"middle_pip", "middle_mcp"}) {
    SCOPED_TRACE(bent);
    JointAngles a = skeleton_->rest_angles();
    a[*skeleton_->find(bent)][0] = 90;
    const std::vector<glm::dvec3> posed = deformer.pose(a);
    double largest = 0;
    for (std::size_t v = 0; v < posed.size(); ++v) {
      const int j = bones.owner[v];
      if (j < 0) continue;
      const std::string& name = skeleton_->joint(j).name;
      if (!name.starts_with("middle") && (name.ends_with("_pip") || name.ends_with("_dip") || name == "thumb_ip"))
        largest = std::max(largest, glm::distance(posed[v], mesh_->positions[v]));
    }
    EXPECT_LT(largest, 0.001 * length);  // the target is 0.1% of the hand's length; the layers reach 0.01%
  }
}

// The palm is a digit of its own: the thumb, which lies against the index's metacarpal at rest,
// gets layers between its skin and the palm's, each side moved by its own bone.
TEST_F(GapLayers, KeepTheThumbApartFromThePalm) {
  const BoneLayout bones = bone_layout(mesh_->positions, *skeleton_);
  const std::vector<int> digit = vertex_digits(*skeleton_, bones);
  const int palm = *skeleton_->find("wrist"), thumb = *skeleton_->find("thumb_cmc");
  const DigitGaps gaps = digit_gaps(mesh_->positions, digit, 1.6);
  const std::vector<GapLayerPoint> layers =
      digit_gap_layers(*mesh_, vertex_normals(mesh_->positions, mesh_->triangles), bones, digit, gaps, {0.4, 0.4, 1.6, 0.18, 0.2});
  int on_palm = 0, on_thumb_facing_palm = 0;
  for (const GapLayerPoint& g : layers) {
    const std::string& name = skeleton_->joint(g.joint).name;
    ASSERT_GE(g.across, 0);
    if (name.ends_with("_cmc") && name != "thumb_cmc" && digit[g.across] == thumb) ++on_palm;
    if (name.starts_with("thumb") && digit[g.across] == palm) ++on_thumb_facing_palm;
  }
  EXPECT_GT(on_palm, 20);
  EXPECT_GT(on_thumb_facing_palm, 20);
}

}  // namespace
}  // namespace handrig
