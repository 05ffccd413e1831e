// Fitting the skeleton to the wrinkles (src/rig/skeleton_fit.h): centres at the axis points'
// midpoints, axes along them with their previous sign, axis_from taking another wrinkle's axis.
#include <gtest/gtest.h>

#include "rig/rig_file.h"
#include "rig/skeleton_fit.h"
#include "support/rig_fixtures.h"
#include "support/vec3_expect.h"

namespace handrig {
namespace {

using testing::expect_near;

/// The finger rig with its joints moved off their wrinkles and the pip axis flipped.
Rig misplaced_finger() {
  Rig rig = read_rig(testing::kFingerRig);
  rig.skeleton.set_center(0, {0.3, 1.5, -0.2});
  rig.skeleton.set_axis(0, 0, glm::normalize(glm::dvec3{-1, 0.2, 0.1}));
  rig.skeleton.set_axis(0, 1, glm::normalize(glm::dvec3{0.1, 0.1, 1}));
  rig.skeleton.set_center(1, {0, 5.4, 0.3});
  rig.skeleton.set_axis(1, 0, glm::normalize(glm::dvec3{1, -0.1, 0}));  // the opposite sign of its wrinkle's axis
  return rig;
}

TEST(SkeletonFit, CentresAndAxesComeFromTheAxisPoints) {
  const Rig rig = misplaced_finger();
  const Skeleton fitted = fit_skeleton_to_wrinkles(rig);
  for (const Wrinkle& w : rig.wrinkles) {
    const glm::dvec3 a = rig.points[*rig.point_index(w.axis_points->first)].position;
    const glm::dvec3 b = rig.points[*rig.point_index(w.axis_points->second)].position;
    const Joint& joint = fitted.joint(*fitted.find(w.joint));
    expect_near(joint.center, (a + b) * 0.5);
    const glm::dvec3 along = glm::normalize(b - a);
    const glm::dvec3 before = rig.skeleton.joint(*fitted.find(w.joint)).dofs[0].axis;
    const double sign = glm::dot(along, before) < 0 ? -1 : 1;
    expect_near(joint.dofs[0].axis, along * sign);
  }
  // The finger's wrinkles put both joints on the y axis with flex axes along -x...
  expect_near(fitted.joint(0).center, {0, 2, 0});
  expect_near(fitted.joint(0).dofs[0].axis, {-1, 0, 0});
  // ...except that pip keeps the +x sign it had.
  expect_near(fitted.joint(1).center, {0, 5, 0});
  expect_near(fitted.joint(1).dofs[0].axis, {1, 0, 0});
  // mcp's second DOF is made perpendicular to the new first axis, near where it was.
  EXPECT_NEAR(glm::dot(fitted.joint(0).dofs[1].axis, fitted.joint(0).dofs[0].axis), 0, 1e-15);
  EXPECT_NEAR(glm::length(fitted.joint(0).dofs[1].axis), 1, 1e-15);
  EXPECT_GT(fitted.joint(0).dofs[1].axis.z, 0.99);
  // Names, parents and limits are untouched.
  for (std::size_t j = 0; j < fitted.size(); ++j) {
    EXPECT_EQ(fitted.joint(j).name, rig.skeleton.joint(j).name);
    EXPECT_EQ(fitted.joint(j).parent, rig.skeleton.joint(j).parent);
    EXPECT_EQ(fitted.joint(j).dofs[0].min, rig.skeleton.joint(j).dofs[0].min);
  }
}

TEST(SkeletonFit, FittingTwiceChangesNothing) {
  Rig rig = misplaced_finger();
  rig.skeleton = fit_skeleton_to_wrinkles(rig);
  const Skeleton again = fit_skeleton_to_wrinkles(rig);
  for (std::size_t j = 0; j < again.size(); ++j) {
    expect_near(again.joint(j).center, rig.skeleton.joint(j).center);
    for (std::size_t d = 0; d < again.joint(j).dofs.size(); ++d)
      expect_near(again.joint(j).dofs[d].axis, rig.skeleton.joint(j).dofs[d].axis);
  }
}

TEST(SkeletonFit, AxisFromTakesTheOtherWrinklesAxisLine) {
  Rig rig = read_rig(testing::kFingerRig);
  Wrinkle& pip = rig.wrinkles[1];
  pip.axis_points.reset();
  pip.axis_from = "mcp";
  rig.skeleton.set_center(1, {0.4, 5, 0.5});
  rig.skeleton.set_axis(1, 0, glm::normalize(glm::dvec3{-1, 0.3, 0}));
  const Skeleton fitted = fit_skeleton_to_wrinkles(rig);
  // mcp's axis is the x axis through (0, 2, 0): pip takes it, its centre projected onto that line.
  expect_near(fitted.joint(1).dofs[0].axis, {-1, 0, 0});
  expect_near(fitted.joint(1).center, {0.4, 2, 0});
}

}  // namespace
}  // namespace handrig
