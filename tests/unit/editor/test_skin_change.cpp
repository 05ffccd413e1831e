// What a pose edit tells the window about the skin it moved: the vertices that differ from the
// skin before it (EditorState::skin_change, which the renderer's partial uploads trust), the
// frozen rows' version (heat maps), and the rest and posed boxes kept with the meshes.
#include <gtest/gtest.h>

#include "editor/point_commands.h"
#include "editor/pose_commands.h"
#include "editor_fixture.h"

namespace handrig::editor {
namespace {

using testing::finger_editor;

/// The vertices where `a` and `b` differ, compared one by one here.
std::vector<std::uint32_t> differing(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t v = 0; v < a.size(); ++v)
    if (a[v] != b[v]) out.push_back(v);
  return out;
}

TEST(SkinChange, APoseEditListsExactlyTheVerticesItMovedFromTheSkinBeforeIt) {
  Editor editor = finger_editor();
  const EditorState& state = editor.state();
  std::vector<glm::dvec3> before = state.skin();
  std::uint64_t version = state.skin_version();
  const std::uint64_t rows = state.frozen_version();
  double last = 0;
  for (const double a : {15.0, 40.0, 40.0, 10.0}) {
    editor.drag(set_joint_angle("pip", "flex", a));
    const SkinChange& change = state.skin_change();
    EXPECT_EQ(change.from, version) << a;
    EXPECT_EQ(change.vertices, differing(before, state.skin())) << a;
    EXPECT_EQ(change.vertices.empty(), a == last) << a << ": the same angle again moves nothing";
    EXPECT_LT(change.vertices.size(), state.skin().size()) << a << ": the pip bend leaves the base where it is";
    EXPECT_EQ(state.frozen_version(), rows) << "a pose edit keeps the rows";
    before = state.skin();
    version = state.skin_version();
    last = a;
  }
  editor.end_drag();
  editor.undo();
  EXPECT_EQ(state.skin_change().from, version);
  EXPECT_EQ(state.skin_change().vertices, differing(before, state.skin()));
}

TEST(SkinChange, ARestEditChangesTheRowsVersionAndTheBoxesFollowTheirMeshes) {
  Editor editor = finger_editor();
  const EditorState& state = editor.state();
  Box3 rest;
  for (const glm::dvec3& p : state.mesh().positions) rest.extend(p);
  EXPECT_EQ(state.rest_box().lo, rest.lo);
  EXPECT_EQ(state.rest_box().hi, rest.hi);
  editor.execute(set_joint_angle("pip", "flex", 60));
  Box3 posed;
  for (const glm::dvec3& p : state.skin()) posed.extend(p);
  EXPECT_EQ(state.skin_box().lo, posed.lo);
  EXPECT_EQ(state.skin_box().hi, posed.hi);
  EXPECT_NE(state.skin_box().hi, rest.hi) << "the bent finger reaches elsewhere";
  const std::uint64_t rows = state.frozen_version();
  const RigPoint& p = state.rig().points.front();
  editor.execute(move_points({{p.id, p.position + glm::dvec3(0.05, 0, 0)}}));
  EXPECT_NE(state.frozen_version(), rows);
  const std::uint64_t moved = state.frozen_version();
  editor.undo();
  EXPECT_NE(state.frozen_version(), moved) << "an undo of a rest edit puts other rows back";
  EXPECT_EQ(state.rest_box().lo, rest.lo) << "the rest mesh is the same";
}

}  // namespace
}  // namespace handrig::editor
