// MeshInsideTest's ray parity (ray_parity_inside.h) against CGAL's Side_of_triangle_mesh: the same
// answer for random points, for points on vertices, edges and faces, and for points aligned with
// a grid mesh's vertices along every axis (where the rays meet edges and CGAL decides).
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "mesh/mesh_io.h"
#include "mesh/mesh_queries.h"
#include "mesh/primitives.h"
#include "mesh/ray_parity_inside.h"
#include "support/cgal_reference.h"

namespace handrig {
namespace {

/// Random points in the mesh's box grown by a tenth, then its vertices, edge midpoints and face
/// centres (on the surface: outside for both).
std::vector<glm::dvec3> probes(const Mesh& mesh, int random_count, unsigned seed) {
  glm::dvec3 lo = mesh.positions[0], hi = lo;
  for (const glm::dvec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::dvec3 pad = 0.1 * (hi - lo);
  std::mt19937 rng(seed);
  std::vector<glm::dvec3> out;
  for (int i = 0; i < random_count; ++i) {
    glm::dvec3 p;
    for (int k = 0; k < 3; ++k) p[k] = std::uniform_real_distribution<double>(lo[k] - pad[k], hi[k] + pad[k])(rng);
    out.push_back(p);
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 7) {
    const auto& f = mesh.triangles[t];
    out.push_back(mesh.positions[f[0]]);
    out.push_back(0.5 * (mesh.positions[f[0]] + mesh.positions[f[1]]));
    out.push_back((mesh.positions[f[0]] + mesh.positions[f[1]] + mesh.positions[f[2]]) / 3.0);
  }
  return out;
}

void expect_same_as_cgal(const Mesh& mesh, const std::vector<glm::dvec3>& points, int& inside_count) {
  const MeshInsideTest inside(mesh);
  const std::vector<char> reference = testing::cgal_inside(mesh, points);
  inside_count = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(inside.contains(points[i]), reference[i] != 0)
        << "point " << i << " (" << points[i].x << ", " << points[i].y << ", " << points[i].z << ")";
    inside_count += reference[i];
  }
}

/// The surface of the cube [0, n]^3 in unit squares, two triangles each, facing out.
Mesh grid_cube(int n) {
  Mesh m;
  std::map<std::tuple<int, int, int>, int> index;
  const auto vertex = [&](int x, int y, int z) {
    const auto [it, added] = index.try_emplace({x, y, z}, static_cast<int>(m.positions.size()));
    if (added) m.positions.push_back(glm::dvec3(x, y, z));
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const auto at = [&](int a, int b) {
            int c[3];
            c[axis] = side * n;
            c[(axis + 1) % 3] = a;
            c[(axis + 2) % 3] = b;
            return vertex(c[0], c[1], c[2]);
          };
          const int p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
          if (side == 1) {
            m.triangles.push_back({p00, p10, p11});
            m.triangles.push_back({p00, p11, p01});
          } else {
            m.triangles.push_back({p00, p11, p10});
            m.triangles.push_back({p00, p01, p11});
          }
        }
  return m;
}

TEST(InsideTestParity, SameAsCgalOnATorusAndASphere) {
  int count = 0;
  const Mesh torus = make_torus(2.0, 0.5, 48, 24);
  expect_same_as_cgal(torus, probes(torus, 3000, 1), count);
  EXPECT_GT(count, 100);  // the random points hit the solid, not only the air
  const Mesh sphere = make_uv_sphere(1.0, 12, 16);
  expect_same_as_cgal(sphere, probes(sphere, 3000, 2), count);
  EXPECT_GT(count, 700);  // a sphere fills 30% of its box grown by a tenth
}

TEST(InsideTestParity, SameAsCgalOnTheBundledHand) {
  const Mesh hand = read_mesh(HANDRIG_SOURCE_DIR "/assets/hand.obj");
  int count = 0;
  expect_same_as_cgal(hand, probes(hand, 4000, 3), count);
  EXPECT_GT(count, 100);
}

TEST(InsideTestParity, PointsAlignedWithTheVerticesOfAGridCube) {
  const Mesh cube = grid_cube(4);
  ASSERT_TRUE(mesh_detail::is_closed_oriented(cube.vertex_count(), cube.triangles));
  std::vector<glm::dvec3> points;
  for (int x = -1; x <= 9; ++x)
    for (int y = -1; y <= 9; ++y)
      for (int z = -1; z <= 9; ++z) points.push_back(0.5 * glm::dvec3(x, y, z));
  // Every ray from these meets the grid's edges: the three axes cannot decide most of them.
  const mesh_detail::RayParityInside parity(cube.positions, cube.triangles);
  int undecided = 0;
  for (const glm::dvec3& p : points) undecided += !parity.contains(p).has_value();
  EXPECT_GT(undecided, 0);
  int count = 0;
  expect_same_as_cgal(cube, points, count);
  EXPECT_EQ(count, 7 * 7 * 7);  // the half-integer and integer points strictly inside [0, 4]^3
}

TEST(InsideTestParity, OpenAndMisorientedMeshesAreNotClosedOriented) {
  const Mesh sphere = make_uv_sphere(1.0, 12, 16);
  EXPECT_TRUE(mesh_detail::is_closed_oriented(sphere.vertex_count(), sphere.triangles));
  Mesh open = sphere;
  open.triangles.pop_back();
  EXPECT_FALSE(mesh_detail::is_closed_oriented(open.vertex_count(), open.triangles));
  Mesh flipped = sphere;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(mesh_detail::is_closed_oriented(flipped.vertex_count(), flipped.triangles));
  // The open sphere is asked of CGAL: its centre, far from the hole, is inside.
  EXPECT_TRUE(MeshInsideTest(open).contains({0.01, 0.02, 0.03}));
}

}  // namespace
}  // namespace handrig
