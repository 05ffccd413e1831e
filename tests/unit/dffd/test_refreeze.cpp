// Local re-freeze after inserting, removing and moving control points equals a full freeze.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "dffd/deformer.h"
#include "dffd/error.h"
#include "support/point_sets.h"

namespace handrig {
namespace {

void expect_same_rows(const Deformer& local, const Deformer& full, int edit) {
  ASSERT_EQ(local.vertex_count(), full.vertex_count());
  ASSERT_EQ(local.nodes().size(), full.nodes().size());
  for (int v = 0; v < static_cast<int>(local.vertex_count()); ++v) {
    ASSERT_EQ(local.binding(v), full.binding(v)) << "edit " << edit << " vertex " << v;
    const auto a = local.row(v), b = full.row(v);
    ASSERT_EQ(a.size(), b.size()) << "edit " << edit << " vertex " << v;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].id, b[i].id) << "edit " << edit << " vertex " << v;
      // Stored in float: coordinates that differ in their last double bits (summed in another
      // order) may round to neighbouring floats.
      ASSERT_NEAR(a[i].u, b[i].u, 0x1p-23 * std::abs(b[i].u) + 1e-12) << "edit " << edit << " vertex " << v;
    }
  }
}

ControlPose jiggle(const Deformer& d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 0.03);
  ControlPose pose;
  for (const auto& c : d.controls()) {
    pose.positions.push_back(c.rest + glm::dvec3{g(rng), g(rng), g(rng)});
    glm::dmat3 J;
    for (int i = 0; i < 9; ++i) J[i % 3][i / 3] += g(rng);  // row by row
    pose.jacobians.push_back(J);
  }
  return pose;
}

class Refreeze : public ::testing::TestWithParam<bool> {};

TEST_P(Refreeze, HundredRandomEditsEqualAFullFreeze) {
  const bool cage = GetParam();
  const auto vertices = testing::uniform_points(2000, 21);
  auto lattice = testing::jittered_grid(64, 0.2, 22);
  for (auto& x : lattice) x = x * 1.2 - glm::dvec3{0.1, 0.1, 0.1};
  std::vector<ControlPoint> controls = testing::as_controls(lattice);
  controls[10].kind = PointKind::Inflation;
  controls[10].weight = 1.4;
  const DffdOptions options{.degree = 3, .cage = {.enabled = cage}};
  Deformer local(vertices, controls, options);

  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> inside(0.02, 0.98);
  int local_edits = 0, edits = 0;
  for (int edit = 0; edit < 100; ++edit) {
    // Edit only points strictly inside the mesh's box, so the cage stays and the edit is local.
    std::vector<int> movable;
    for (std::size_t k = 0; k < local.control_count(); ++k) {
      const glm::dvec3& p = local.controls()[k].rest;
      if (p.x > 0 && p.x < 1 && p.y > 0 && p.y < 1 && p.z > 0 && p.z < 1) movable.push_back(static_cast<int>(k));
    }
    const int op = movable.size() < 10 ? 0 : static_cast<int>(rng() % 3);
    EditStats stats;
    if (op == 0) {
      ControlPoint c{{inside(rng), inside(rng), inside(rng)}, PointKind::Standard, 1.0, std::nullopt};
      if (rng() % 5 == 0) c.kind = PointKind::Inflation, c.weight = 2.0;
      if (rng() % 7 == 0) {
        const int v = static_cast<int>(rng() % vertices.size());
        bool taken = false;
        for (const auto& o : local.controls()) taken = taken || o.vertex == v;
        if (!taken) c = {vertices[v], PointKind::Constraint, 1.0, v};
      }
      stats = local.insert_control_point(c);
    } else if (op == 1) {
      stats = local.remove_control_point(movable[rng() % movable.size()]);
    } else {
      const int k = movable[rng() % movable.size()];
      if (local.controls()[k].vertex) continue;
      stats = local.move_control_point(k, {inside(rng), inside(rng), inside(rng)});
    }
    ++edits;
    local_edits += !stats.full;
    if (!stats.full) {
      EXPECT_LT(stats.recomputed, vertices.size());
    }
    const Deformer full(vertices, local.controls(), options);
    expect_same_rows(local, full, edit);
    if (::testing::Test::HasFatalFailure()) return;
    if (edit % 10 == 0) {
      const ControlPose pose = jiggle(local, edit);
      const auto a = local.deform(pose), b = full.deform(pose);
      // The same float rows give the same positions; a coordinate a float apart moves them by
      // 2^-24 of the motion (0.03 here) and less.
      for (std::size_t v = 0; v < a.size(); ++v) ASSERT_LE(glm::distance(a[v], b[v]), 1e-9) << "edit " << edit;
    }
  }
  EXPECT_GT(edits, 90);
  if (cage) EXPECT_EQ(local_edits, edits) << "with the cage on, interior edits never touch the hull";
  else EXPECT_GT(local_edits, edits / 2);
}

INSTANTIATE_TEST_SUITE_P(CageOnAndOff, Refreeze, ::testing::Bool());

TEST(RefreezeEdits, AFailedEditChangesNothing) {
  const auto vertices = testing::uniform_points(500, 31);
  auto lattice = testing::jittered_grid(27, 0.2, 32);
  for (auto& x : lattice) x = x * 1.2 - glm::dvec3{0.1, 0.1, 0.1};
  Deformer d(vertices, testing::as_controls(lattice));
  const auto before = d.controls().size();
  EXPECT_THROW(d.insert_control_point({lattice[3], PointKind::Standard, 1.0, std::nullopt}), InputError);
  EXPECT_THROW(d.move_control_point(4, lattice[5]), InputError);
  EXPECT_THROW(d.remove_control_point(99), InputError);
  EXPECT_THROW(d.insert_control_point({{0.5, 0.5, NAN}, PointKind::Standard, 1.0, std::nullopt}), InputError);
  EXPECT_EQ(d.controls().size(), before);
  expect_same_rows(d, Deformer(vertices, testing::as_controls(lattice)), -1);
}

// Local edits keep the constraint table at the bound vertices only: inserting a constraint point
// on a taken vertex fails naming both and changes nothing; removing one shifts the others' indices,
// and the rows then match a full freeze of the same points.
TEST(RefreezeEdits, ConstraintPointsThroughLocalEdits) {
  const auto vertices = testing::uniform_points(800, 51);
  auto lattice = testing::jittered_grid(64, 0.2, 52);
  for (auto& x : lattice) x = x * 1.2 - glm::dvec3{0.1, 0.1, 0.1};
  std::vector<ControlPoint> controls = testing::as_controls(lattice);
  for (const int v : {10, 20, 30}) controls.push_back({vertices[v], PointKind::Constraint, 1.0, v});
  Deformer d(vertices, controls);
  try {
    d.insert_control_point({vertices[20] + glm::dvec3{1e-3, 0, 0}, PointKind::Constraint, 1.0, 20});
    ADD_FAILURE() << "a second point on vertex 20 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("control points 65 and 67 are both bound to vertex 20"), std::string::npos) << e.what();
  }
  expect_same_rows(d, Deformer(vertices, controls), -1);
  ASSERT_FALSE(d.remove_control_point(64).full);  // the one on vertex 10: 65 and 66 become 64 and 65
  controls.erase(controls.begin() + 64);
  ASSERT_FALSE(d.insert_control_point({vertices[10], PointKind::Constraint, 1.0, 10}).full);
  controls.push_back({vertices[10], PointKind::Constraint, 1.0, 10});
  ASSERT_FALSE(d.remove_control_point(65).full);  // the one on vertex 30
  controls.erase(controls.begin() + 65);
  expect_same_rows(d, Deformer(vertices, controls), -1);
  for (const int v : {10, 20}) EXPECT_EQ(d.binding(v), VertexBinding::Constraint) << v;
  EXPECT_EQ(d.binding(30), VertexBinding::Free);
  const auto row = d.row(10);
  ASSERT_EQ(row.size(), 1u);
  EXPECT_EQ(row[0].id, d.node_of_control(65));
}

TEST(RefreezeEdits, ChangingAWeightKeepsTheFastPathExact) {
  const auto vertices = testing::uniform_points(1000, 41);
  auto lattice = testing::jittered_grid(64, 0.2, 42);
  for (auto& x : lattice) x = x * 1.2 - glm::dvec3{0.1, 0.1, 0.1};
  Deformer d(vertices, testing::as_controls(lattice), {.double_coefficients = true});  // to 1e-9
  d.set_control_point_weight(21, PointKind::Inflation, 2.5);
  ControlPose pose = jiggle(d, 7);
  const auto a = d.deform(pose), b = d.deform_reference(pose);
  for (std::size_t v = 0; v < a.size(); ++v) ASSERT_LE(glm::distance(a[v], b[v]), 1e-9);
}

}  // namespace
}  // namespace handrig

namespace handrig {
namespace {

TEST(RefreezeEdits, AConstraintPointTurnedInflationKeepsTheFastPathExact) {
  const auto vertices = testing::uniform_points(1000, 51);
  auto lattice = testing::jittered_grid(64, 0.2, 52);
  for (auto& x : lattice) x = x * 1.2 - glm::dvec3{0.1, 0.1, 0.1};
  auto controls = testing::as_controls(lattice);
  controls.push_back({vertices[17], PointKind::Constraint, 1.0, 17});
  Deformer d(vertices, controls, {.double_coefficients = true});  // to 1e-9
  const int k = static_cast<int>(controls.size()) - 1;
  d.set_control_point_weight(k, PointKind::Inflation, 2.5);
  EXPECT_EQ(d.binding(17), VertexBinding::Free);
  const ControlPose pose = jiggle(d, 8);
  const auto a = d.deform(pose), b = d.deform_reference(pose);
  for (std::size_t v = 0; v < a.size(); ++v) ASSERT_LE(glm::distance(a[v], b[v]), 1e-9) << v;
}

/// Undoing an insertion by removing the point again recomputes its region, which sums the same
/// coordinates in another order; putting back the rows each edit replaced gives the first freeze
/// back bit for bit, and its deformation too.
TEST(RefreezeEdits, RestoringTheRowsTheEditsReplacedGivesTheFreezeBackBitForBit) {
  const auto vertices = testing::uniform_points(2000, 31);
  auto lattice = testing::jittered_grid(64, 0.2, 32);
  for (auto& x : lattice) x = x * 1.2 - glm::dvec3{0.1, 0.1, 0.1};
  Deformer d(vertices, testing::as_controls(lattice), {.degree = 3, .cage = {.enabled = false}});
  const SavedRows all = d.saved_rows([&] {
    std::vector<int> v(d.vertex_count());
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<int>(k);
    return v;
  }());
  const ControlPose pose = jiggle(d, 33);
  const std::vector<glm::dvec3> deformed = d.deform(pose);

  const EditStats inserted = d.insert_control_point({{0.52, 0.47, 0.55}, PointKind::Standard, 1.0, std::nullopt});
  ASSERT_FALSE(inserted.full);
  ASSERT_GT(inserted.previous.vertices.size(), 0u);
  EXPECT_EQ(inserted.previous.vertices.size(), inserted.recomputed);
  const EditStats removed = d.remove_control_point(static_cast<int>(d.control_count()) - 1);
  d.restore_rows(rows_without(removed.previous, inserted.previous.vertices));  // what the removal alone touched
  d.restore_rows(inserted.previous);

  for (std::size_t k = 0; k < all.vertices.size(); ++k) {
    const int v = all.vertices[k];
    ASSERT_EQ(d.binding(v), all.bindings[k]) << "vertex " << v;
    const auto now = d.row(v);
    const auto then = all.row(k);
    ASSERT_EQ(now.size(), then.size()) << "vertex " << v;
    for (std::size_t i = 0; i < now.size(); ++i) {
      EXPECT_EQ(now[i].id, then[i].id) << "vertex " << v;
      EXPECT_EQ(now[i].u, then[i].u) << "vertex " << v;
    }
  }
  EXPECT_EQ(d.deform(pose), deformed);
  SavedRows bad = inserted.previous;
  bad.entries[0].id = 10000;
  EXPECT_THROW(d.restore_rows(bad), std::invalid_argument) << "a node that does not exist";
}

}  // namespace
}  // namespace handrig
