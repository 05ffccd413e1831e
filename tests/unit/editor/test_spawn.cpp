// Spawning control points from picks (src/editor/spawn_placement.h, point_commands.h): where each
// kind goes at rest, a pick on the posed skin mapped back to rest through its triangle, and the
// new point joining the wrinkle of the segment it is on so posing moves it at once.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dffd/box3.h"
#include "editor/joint_commands.h"
#include "editor/joint_segments.h"
#include "editor/point_commands.h"
#include "editor/pose_commands.h"
#include "editor/rig_lookup.h"
#include "editor_fixture.h"
#include "rig/rigid.h"
#include "view/projection.h"

namespace handrig::editor {
namespace {

using ::testing::HasSubstr;
using testing::finger_editor;

glm::dvec3 centroid(const Mesh& mesh, int t) {
  const auto& tri = mesh.triangles[t];
  return (mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) * (1.0 / 3.0);
}

glm::dvec3 unit_normal(const Mesh& mesh, int t) {
  const auto& tri = mesh.triangles[t];
  const glm::dvec3 n = glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]], mesh.positions[tri[2]] - mesh.positions[tri[0]]);
  return glm::normalize(n);
}

/// A triangle of the finger whose rest centroid has y in (lo, hi) and lies on the side facing
/// `side` (the back, +z, by default).
int triangle_between(const Mesh& mesh, double lo, double hi, const glm::dvec3& side = {0, 0, 1}) {
  for (std::size_t t = 0; t < mesh.face_count(); ++t) {
    const glm::dvec3 c = centroid(mesh, static_cast<int>(t));
    if (c.y > lo && c.y < hi && glm::dot(c, side) > 0.7) return static_cast<int>(t);
  }
  return -1;
}

const RigPoint& newest(const Editor& e) { return e.state().rig().points.back(); }

const Wrinkle& wrinkle(const Editor& e, const std::string& name) { return e.state().rig().wrinkles[*e.state().rig().wrinkle_index(name)]; }

TEST(Spawn, StandardPointOverTheTriangleBarycentreAtAnOffsetRelativeToTheMesh) {
  Editor editor = finger_editor();
  const Mesh& mesh = editor.state().mesh();
  const int t = triangle_between(mesh, 6, 8);
  ASSERT_GE(t, 0);
  const std::string note = editor.execute(spawn_point(PointKind::Standard, {t, {0.7, 0.2, 0.1}}));
  const RigPoint p = newest(editor);  // a copy: the next edit replaces the rig
  Box3 box;
  for (const glm::dvec3& v : mesh.positions) box.extend(v);
  const double offset = 0.015 * box.diagonal();
  EXPECT_EQ(p.id, 219);
  EXPECT_EQ(p.kind, PointKind::Standard);
  EXPECT_EQ(p.triangle, t);
  EXPECT_DOUBLE_EQ(*p.offset, offset);
  EXPECT_LT(glm::distance(p.position, centroid(mesh, t) + unit_normal(mesh, t) * offset), 1e-12);
  EXPECT_EQ(editor.state().selection.points.back(), 219);
  EXPECT_THAT(note, HasSubstr("spawned standard point 219, influenced by wrinkle pip"));
  EXPECT_EQ(wrinkle(editor, "pip").influenced_points.back(), 219);
}

TEST(Spawn, ConstraintPointOnTheNearestCornerBoundToIt) {
  Editor editor = finger_editor();
  const Mesh& mesh = editor.state().mesh();
  const int t = triangle_between(mesh, 6, 8);
  editor.execute(spawn_point(PointKind::Constraint, {t, {0.1, 0.2, 0.7}}));
  const RigPoint p = newest(editor);  // a copy: the next edit replaces the rig
  EXPECT_EQ(p.vertex, mesh.triangles[t][2]);
  EXPECT_EQ(p.position, mesh.positions[mesh.triangles[t][2]]);
  EXPECT_FALSE(p.offset);
  // Posed, its vertex follows it exactly.
  editor.execute(set_joint_angle("pip", "flex", 70));
  const int k = *editor.state().rig().point_index(p.id);
  EXPECT_EQ(editor.state().skin()[*p.vertex], editor.state().control_pose().positions[k]);
}

TEST(Spawn, InflationPointFurtherOut) {
  Editor editor = finger_editor();
  const Mesh& mesh = editor.state().mesh();
  const int t = triangle_between(mesh, 6, 8);
  editor.execute(spawn_point(PointKind::Inflation, {t, {0.3, 0.3, 0.4}}));
  const RigPoint p = newest(editor);  // a copy: the next edit replaces the rig
  EXPECT_EQ(p.kind, PointKind::Inflation);
  EXPECT_GT(*p.offset, 0.05 * 10);
  EXPECT_LT(glm::distance(p.position, centroid(mesh, t) + unit_normal(mesh, t) * *p.offset), 1e-12);
}

TEST(Spawn, APickOnThePosedSkinMapsBackToRestAndPosingMovesThePointAtOnce) {
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("pip", "flex", 90));
  editor.set_view(view::NamedView::side);
  const Mesh& mesh = editor.state().mesh();
  const int t = triangle_between(mesh, 7, 8.5, {-1, 0, 0});  // facing the side view's camera (-x)
  // Where triangle t's centroid is on the posed skin, and its pixel from the side.
  const auto& tri = mesh.triangles[t];
  const glm::dvec3 posed = (editor.state().skin()[tri[0]] + editor.state().skin()[tri[1]] + editor.state().skin()[tri[2]]) * (1.0 / 3.0);
  const auto pixel = view::project(editor.state().view.camera, editor.state().view.viewport, posed);
  ASSERT_TRUE(pixel);
  const SkinPick pick = editor.pick(pixel->pixel);
  const glm::dvec3 rest = rest_point(mesh, pick);
  EXPECT_LT(glm::distance(rest, centroid(mesh, t)), 0.3);  // the same place at rest, not where the posed skin is
  EXPECT_GT(glm::distance(rest, posed), 2.0);
  editor.execute(spawn_point(PointKind::Standard, pick));
  const RigPoint p = newest(editor);  // a copy: the next edit replaces the rig
  EXPECT_GT(p.position.y, 6.5);  // at rest, on the distal segment
  // It rides with pip: turned 90 degrees about -x through (0, 5, 0): (x, y, z) - c -> (x, z, -y).
  const glm::dvec3 r = p.position - glm::dvec3{0, 5, 0};
  const glm::dvec3 expected = glm::dvec3{0, 5, 0} + glm::dvec3{r.x, r.z, -r.y};
  EXPECT_LT(glm::distance(editor.state().control_pose().positions.back(), expected), 1e-9);
}

TEST(Spawn, APointJoinsTheSelectedWrinkleNotTheSegmentsAndSaysSo) {
  Editor editor = finger_editor();
  const int t = triangle_between(editor.state().mesh(), 6, 8);  // on pip's segment
  editor.select_wrinkle("mcp");
  const std::string note = editor.execute(spawn_point(PointKind::Standard, {t, {0.7, 0.2, 0.1}}));
  const int id = newest(editor).id;
  EXPECT_TRUE(contains(wrinkle(editor, "mcp").influenced_points, id));
  EXPECT_FALSE(contains(wrinkle(editor, "pip").influenced_points, id)) << "it slipped into the neighbour's wrinkle";
  EXPECT_THAT(note, HasSubstr("influenced by the selected wrinkle mcp (the skin there is on the segment of pip)"));
}

TEST(Spawn, ABasePointJoinsNoWrinkle) {
  Editor editor = finger_editor();
  const int t = triangle_between(editor.state().mesh(), 0.2, 1.5);
  const std::string note = editor.execute(spawn_point(PointKind::Standard, {t, {0.3, 0.3, 0.4}}));
  EXPECT_THAT(note, HasSubstr("in no wrinkle (no joint moves that part)"));
}

TEST(Spawn, APointOnTheSegmentOfAJointWithoutWrinkleSaysSo) {
  Editor editor = finger_editor();
  editor.execute(add_joint("dip", "pip", {0, 7.5, 0}));
  const int t = triangle_between(editor.state().mesh(), 8, 8.8);
  const std::string note = editor.execute(spawn_point(PointKind::Standard, {t, {0.3, 0.3, 0.4}}));
  EXPECT_THAT(note, HasSubstr("in no wrinkle (joint dip has none yet)"));
}

TEST(Picking, FollowsThePosedSkin) {
  Editor editor = finger_editor();
  editor.set_view(view::NamedView::back);
  const auto tip = view::project(editor.state().view.camera, editor.state().view.viewport, {0.1, 8.8, 0.5});
  ASSERT_TRUE(tip);
  ASSERT_TRUE(editor.pick_skin(tip->pixel));
  editor.execute(set_joint_angle("pip", "flex", 90));  // the tip now points away from the camera
  EXPECT_FALSE(editor.pick_skin(tip->pixel));
  editor.undo();
  EXPECT_TRUE(editor.pick_skin(tip->pixel));
}

TEST(Picking, APointNearTheCursor) {
  Editor editor = finger_editor();
  editor.set_view(view::NamedView::back);
  const int k = *editor.state().rig().point_index(170);
  const auto at = view::project(editor.state().view.camera, editor.state().view.viewport, editor.state().control_pose().positions[k]);
  ASSERT_TRUE(at);
  EXPECT_EQ(editor.point_at({at->pixel.x + 2, at->pixel.y - 1}), 170);
  EXPECT_EQ(editor.point_at({1, 1}), std::nullopt);
}

TEST(JointSegments, TheFingersSegments) {
  const Skeleton& s = testing::finger_document().rig.skeleton;
  EXPECT_EQ(segment_joint(s, {0, 1, 1}), std::nullopt);  // the base, behind the root mcp
  EXPECT_EQ(segment_joint(s, {0, 3, 1}), 0);             // mcp's segment
  EXPECT_EQ(segment_joint(s, {0, 7, 1}), 1);             // pip's
  EXPECT_EQ(segment_joint(s, {0, 12, 0}), 1);            // beyond the tip: still pip's
}

}  // namespace
}  // namespace handrig::editor
