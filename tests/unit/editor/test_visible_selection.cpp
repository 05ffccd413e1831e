// Box and click selection take only the points the posed skin does not hide, unless x-ray is on
// (Editor::points_in_box, point_at, point_visible); and which digit a point is on (point_digits.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "editor/point_digits.h"
#include "editor_fixture.h"
#include "rig/rig_file.h"
#include "view/projection.h"

namespace handrig::editor {
namespace {

using testing::finger_editor;

std::vector<int> sorted(std::vector<int> ids) {
  std::sort(ids.begin(), ids.end());
  return ids;
}

/// The constraint points sit on the skin: one on the side facing the camera is visible, its
/// mirror across the finger (same id order, the far side) is not.
TEST(VisibleSelection, ABoxOverTheWholeViewTakesOnlyTheNearSide) {
  for (const auto view : {view::NamedView::back, view::NamedView::palm}) {
    Editor editor = finger_editor();
    editor.set_view(view);
    const std::vector<int> seen = editor.points_in_box({0, 0}, {400, 400});
    const std::vector<int> all = editor.points_in_box({0, 0}, {400, 400}, true);
    ASSERT_EQ(all.size(), editor.state().rig().points.size());
    EXPECT_LT(seen.size(), all.size());
    EXPECT_GT(seen.size(), 0u);
    for (const int id : seen) EXPECT_TRUE(editor.point_visible(id)) << id;
    // A point hidden here lies behind the skin: the ray from the eye meets the skin first.
    int hidden = 0;
    for (const int id : all) hidden += !editor.point_visible(id);
    EXPECT_EQ(seen.size() + hidden, all.size());
  }
}

TEST(VisibleSelection, TheBackAndThePalmSeeDifferentConstraintPoints) {
  Editor back = finger_editor(), palm = finger_editor();
  back.set_view(view::NamedView::back);
  palm.set_view(view::NamedView::palm);
  const std::vector<int> from_back = sorted(back.points_in_box({0, 0}, {400, 400}));
  const std::vector<int> from_palm = sorted(palm.points_in_box({0, 0}, {400, 400}));
  const Rig& rig = back.state().rig();
  // The finger runs along y, its back faces +z (the back view's eye), its palm -z. Constraint
  // points well on one side are seen from that side only (those near the sides from both).
  double reach = 0;
  for (const RigPoint& p : rig.points) reach = std::max(reach, std::abs(p.position.z));
  int back_side = 0, palm_side = 0;
  for (const RigPoint& p : rig.points) {
    if (p.kind != PointKind::Constraint || std::abs(p.position.z) < 0.5 * reach) continue;
    const bool b = std::binary_search(from_back.begin(), from_back.end(), p.id);
    const bool q = std::binary_search(from_palm.begin(), from_palm.end(), p.id);
    if (p.position.z > 0) EXPECT_TRUE(b && !q) << "constraint point " << p.id << " on the back";
    else EXPECT_TRUE(q && !b) << "constraint point " << p.id << " on the palm side";
    back_side += b, palm_side += q;
  }
  EXPECT_GT(back_side, 0);
  EXPECT_GT(palm_side, 0);
}

TEST(VisibleSelection, AClickSkipsAHiddenPointForTheVisibleOneOrNothing) {
  Editor editor = finger_editor();
  editor.set_view(view::NamedView::back);
  int tested = 0;
  for (const RigPoint& p : editor.state().rig().points) {
    if (editor.point_visible(p.id)) continue;
    const auto at = view::project(editor.state().view.camera, editor.state().view.viewport,
                                  editor.state().control_pose().positions[&p - editor.state().rig().points.data()]);
    if (!at) continue;
    const std::optional<int> hit = editor.point_at(at->pixel);
    EXPECT_NE(hit, std::optional<int>(p.id)) << "the hidden point " << p.id << " was picked";
    if (hit) EXPECT_TRUE(editor.point_visible(*hit));
    EXPECT_TRUE(editor.point_at(at->pixel, true).has_value());
    ++tested;
  }
  EXPECT_GT(tested, 0);
}

TEST(PointDigits, TheBundledHandsPointsFallOnTheirFingers) {
  const Rig rig = read_rig(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json");
  const Skeleton& s = rig.skeleton;
  const auto index_of = [&](const std::string& name) {
    for (std::size_t j = 0; j < s.size(); ++j)
      if (s.joint(static_cast<int>(j)).name == name) return static_cast<int>(j);
    return -1;
  };
  EXPECT_EQ(joint_digit(s, index_of("index_dip")), index_of("index_cmc"));
  EXPECT_EQ(joint_digit(s, index_of("middle_pip")), index_of("middle_cmc"));
  EXPECT_EQ(joint_digit(s, index_of("wrist")), std::nullopt);
  std::vector<int> index_points, middle_points;
  for (const Wrinkle& w : rig.wrinkles) {
    if (w.joint == "index_dip") index_points = w.wrinkle_points;
    if (w.joint == "middle_dip") middle_points = w.wrinkle_points;
  }
  ASSERT_FALSE(index_points.empty());
  ASSERT_FALSE(middle_points.empty());
  EXPECT_EQ(digits_of_points(rig, index_points), std::vector<std::string>{"index_cmc"});
  std::vector<int> both = index_points;
  both.insert(both.end(), middle_points.begin(), middle_points.end());
  EXPECT_EQ(digits_of_points(rig, both), (std::vector<std::string>{"index_cmc", "middle_cmc"}));
  EXPECT_EQ(points_of_digit(rig, both, index_of("middle_cmc")), middle_points);
}

}  // namespace
}  // namespace handrig::editor
