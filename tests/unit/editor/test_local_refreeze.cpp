// After edits at rest the editor's deformer, kept in step by local re-freeze, equals a full freeze
// of the edited rig: same bindings, rows equal to 1e-12 (relative) once node ids are mapped
// (the editor's control order is a permutation of the rig's) and sorted.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "editor/point_commands.h"
#include "editor/pose_commands.h"
#include "editor/rig_commands.h"
#include "editor_fixture.h"

namespace handrig::editor {
namespace {

using testing::finger_editor;

/// The largest difference between the editor's frozen rows and those of a full freeze of its
/// rig, node ids mapped to the full freeze's (the editor's control order is a permutation of the
/// rig's); an entry missing from one row counts as 0 (neighbours of coordinate ~1e-17 come and go
/// with the triangulation). Bindings must agree.
double largest_row_difference(const EditorState& state) {
  const Rig& rig = state.rig();
  const Deformer& live = state.deformer().deformer();
  DffdOptions options = rig.dffd;
  options.threads = 1;
  const Deformer full(state.mesh().positions, rig.control_points(), options);
  EXPECT_EQ(live.cage_count(), full.cage_count());
  const int cage = full.cage_count();
  double largest = 0;
  for (int v = 0; v < static_cast<int>(state.mesh().vertex_count()); ++v) {
    EXPECT_EQ(live.binding(v), full.binding(v)) << "vertex " << v;
    std::map<int, double> difference;
    for (const NeighborWeight& e : live.row(v))
      difference[e.id < cage ? e.id : cage + *rig.point_index(state.deformer().id_of_control(e.id - cage))] += e.u;
    for (const NeighborWeight& e : full.row(v)) difference[e.id] -= e.u;
    for (const auto& [node, d] : difference) largest = std::max(largest, std::abs(d));
  }
  return largest;
}

TEST(LocalRefreeze, AfterSpawnsMovesKindChangesAndDeletesEqualsFullFreeze) {
  Editor editor = finger_editor();
  editor.execute(set_joint_angle("pip", "flex", 45));
  editor.execute(spawn_point(PointKind::Standard, {400, {0.2, 0.3, 0.5}}));
  editor.execute(spawn_point(PointKind::Constraint, {410, {0.9, 0.05, 0.05}}));
  editor.execute(spawn_point(PointKind::Inflation, {300, {0.3, 0.3, 0.4}}, 0.2));
  editor.execute(move_points({{170, {0.1, 6.4, 1.4}}, {171, {0.2, 6.6, 1.3}}}));
  editor.execute(set_point_kind({132}, PointKind::Standard));
  editor.execute(set_point_weight({172}, 3));
  editor.execute(delete_points({100, 175, 163}));
  EXPECT_LE(largest_row_difference(editor.state()), 1e-12);
  // Undo puts deleted points back at their index in the rig but at the end of the deformer.
  editor.undo();
  editor.undo();
  EXPECT_LE(largest_row_difference(editor.state()), 1e-12);
  const std::vector<glm::dvec3> posed = editor.state().skin();
  LiveDeformer fresh(editor.state().rig(), editor.state().mesh().positions, 1);
  std::vector<glm::dvec3> expected(posed.size());
  fresh.deform(editor.state().rig(), editor.state().control_pose(), expected);
  EXPECT_LE(testing::skin_difference(posed, expected), 1e-12);
}

// A constraint point re-bound onto vertex 131 (ring y = 2.5 of the capsule) makes every vertex of
// that ring cospherical with the mcp ring of constraint points (two coaxial circles of radius 1 lie
// on one sphere), within rounding of circumcircles of Delaunay facets. Local re-freeze and full
// freeze triangulate the cospherical points differently; both must give the continuous value
// (vertex 141, coordinate of the moved point: 0.0169, as CGAL gives 1e-9 off the sphere).
TEST(LocalRefreeze, AConstraintPointReboundOntoACosphericalRing) {
  Editor editor = finger_editor();
  editor.execute(move_points({{131, {0.8, 2.4, 0.75}}}));
  EXPECT_LE(largest_row_difference(editor.state()), 1e-12);
}

TEST(LocalRefreeze, PosingOnlyDeformsAndAnEditAtRestRecomputesOnlyNearbyVertices) {
  Editor editor = finger_editor();
  const std::size_t v = editor.state().mesh().vertex_count();
  editor.execute(set_joint_angle("pip", "flex", 45));
  EXPECT_FALSE(editor.state().deformer().last_update().full);
  EXPECT_EQ(editor.state().deformer().last_update().recomputed, 0u);
  const RigPoint& p = editor.state().rig().points[*editor.state().rig().point_index(200)];
  editor.execute(move_points({{200, p.position + glm::dvec3{0, 0.05, 0}}}));
  EXPECT_FALSE(editor.state().deformer().last_update().full);
  EXPECT_GT(editor.state().deformer().last_update().recomputed, 0u);
  EXPECT_LT(editor.state().deformer().last_update().recomputed, v / 2);
  editor.undo();
  EXPECT_FALSE(editor.state().deformer().last_update().full);
  editor.execute(set_degree(1));
  EXPECT_TRUE(editor.state().deformer().last_update().full);
  EXPECT_EQ(editor.state().deformer().last_update().recomputed, v);
}

}  // namespace
}  // namespace handrig::editor
