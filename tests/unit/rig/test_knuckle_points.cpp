// Knuckle points (src/rig/knuckle_points.h): on a capsule finger whose numbers are known by hand,
// and in the auto-rig of the bundled hand.
#include <gtest/gtest.h>

#include "mesh/mesh_io.h"
#include "mesh/mesh_queries.h"
#include "mesh/primitives.h"
#include "rig/autorig.h"
#include "rig/bone_layout.h"
#include "rig/hand_skeleton.h"
#include "rig/knuckle_points.h"
#include "rig/posing.h"
#include "rig/skeleton_fit.h"

namespace handrig {
namespace {

/// A capsule of radius 1 along +y from 0 to 9: the wrist at the origin, an MCP at y = 3 and a PIP
/// at y = 6, each flexing about +x (so the finger bends towards +z: the back is -z).
struct CapsuleFinger {
  Mesh mesh = make_capsule(1.0, 9.0, 4, 9, 16);
  Skeleton skeleton{{{"wrist", -1, {0, 0, 0}, {{"flex", {1, 0, 0}, -90, 90}}},
                     {"index_mcp", 0, {0, 3, 0}, {{"flex", {1, 0, 0}, -90, 90}}},
                     {"index_pip", 1, {0, 6, 0}, {{"flex", {1, 0, 0}, -90, 90}}}}};
  BoneLayout bones = bone_layout(mesh.positions, skeleton);
};

TEST(KnucklePoints, OneOverTheBackOfEachMcpReachTimesTheSkinOut) {
  const CapsuleFinger f;
  for (const double reach : {1.2, 1.5}) {
    const std::vector<KnucklePoint> k = knuckle_points(f.mesh.positions, f.skeleton, f.bones, reach);
    ASSERT_EQ(k.size(), 1u);  // the wrist and the PIP are not MCPs
    EXPECT_EQ(k[0].joint, 1);
    // The capsule has a vertex at (0, 3, -1): the skin on the back in the joint's plane.
    EXPECT_NEAR(glm::distance(k[0].foot, glm::dvec3(0, 3, -1)), 0, 1e-9);
    EXPECT_NEAR(glm::distance(k[0].position, glm::dvec3(0, 3, -reach)), 0, 1e-9);
  }
}

TEST(KnucklePoints, TheAutorigTurnsThemByHalfTheAngleOutsideTheSkinWithTheirCurve) {
  const Mesh mesh = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  AutorigOptions options;
  options.knuckle_reach = kKnuckleReach;
  const Rig rig = autorig(mesh, hand_skeleton(default_hand_joints()), "hand.obj", options);
  const PointMotions motions = assign_point_motions(rig);
  const MeshInsideTest inside(mesh);
  int knuckles = 0;
  Rig without = rig;
  without.wrinkles.clear();
  for (const Wrinkle& w : rig.wrinkles) {
    if (!w.name.ends_with("_knuckle")) {
      without.wrinkles.push_back(w);
      continue;
    }
    ++knuckles;
    ASSERT_EQ(w.wrinkle_points.size(), 1u);
    ASSERT_TRUE(w.inflation_point);
    EXPECT_EQ(*w.inflation_point, w.wrinkle_points[0]);
    EXPECT_TRUE(w.joint.ends_with("_mcp"));
    const int k = w.wrinkle_points[0];
    EXPECT_FALSE(inside.contains(rig.points[k].position)) << w.name;
    EXPECT_EQ(motions.motions[k].role, PointMotion::Role::Line) << w.name;
    ASSERT_EQ(motions.motions[k].joints.size(), 1u);
    EXPECT_EQ(rig.skeleton.joint(motions.motions[k].joints[0]).name, w.joint);
    JointAngles angles = rig.skeleton.rest_angles();
    const int j = *rig.skeleton.find(w.joint);
    angles[j][0] = 90;
    const ControlPose pose = pose_control_points(rig, motions, angles);
    EXPECT_DOUBLE_EQ(pose.weights[k], options.knuckle_curve.back().second) << w.name;
    // Half the angle about the joint's centre: the point keeps its distance from the centre and
    // turns by 45 degrees.
    const glm::dvec3 c = rig.skeleton.joint(j).center, a = rig.points[k].position - c, b = pose.positions[k] - c;
    EXPECT_NEAR(glm::length(b), glm::length(a), 1e-9 * glm::length(a));
    EXPECT_NEAR(glm::dot(a, b) / glm::dot(a, a), std::cos(0.25 * 3.14159265358979), 1e-9) << w.name;
  }
  EXPECT_EQ(knuckles, 5);  // the four fingers' MCPs and the thumb's
  for (const Wrinkle& w : autorig(mesh, hand_skeleton(default_hand_joints()), "hand.obj").wrinkles)
    EXPECT_FALSE(w.name.ends_with("_knuckle")) << "off by default";
  // Fitting the skeleton to the wrinkles ends with each MCP's own line, as without them.
  const Skeleton fitted = fit_skeleton_to_wrinkles(rig), plain = fit_skeleton_to_wrinkles(without);
  for (std::size_t j = 0; j < fitted.size(); ++j) {
    EXPECT_EQ(fitted.joint(j).center, plain.joint(j).center) << fitted.joint(j).name;
    EXPECT_EQ(fitted.joint(j).dofs[0].axis, plain.joint(j).dofs[0].axis) << fitted.joint(j).name;
  }
}

}  // namespace
}  // namespace handrig
