#include "dffd/tet_mesh.h"

#include <algorithm>

namespace handrig {

glm::dvec3 circumcenter(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3) {
  using L = long double;
  struct V {
    L x, y, z;
  };
  const auto sub = [](const glm::dvec3& a, const glm::dvec3& b) { return V{L(a.x) - b.x, L(a.y) - b.y, L(a.z) - b.z}; };
  const auto cross = [](const V& a, const V& b) {
    return V{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  };
  const auto dot = [](const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; };
  const V a = sub(p1, p0), b = sub(p2, p0), d = sub(p3, p0);
  const V bd = cross(b, d), da = cross(d, a), ab = cross(a, b);
  const L s = 1 / (2 * dot(a, bd)), a2 = dot(a, a) * s, b2 = dot(b, b) * s, d2 = dot(d, d) * s;
  return {static_cast<double>(p0.x + (a2 * bd.x + b2 * da.x + d2 * ab.x)),
          static_cast<double>(p0.y + (a2 * bd.y + b2 * da.y + d2 * ab.y)),
          static_cast<double>(p0.z + (a2 * bd.z + b2 * da.z + d2 * ab.z))};
}

double center_error(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3, const glm::dvec3& c) {
  constexpr double eps = 0x1p-52;
  const glm::dvec3 a = p1 - p0, b = p2 - p0, d = p3 - p0, q = c - p0;
  // The exact centre c* solves A (c* - p0) = h with rows of A the edges a, b, d and h_k = |edge_k|^2 / 2.
  const glm::dvec3 r{glm::dot(a, q) - 0.5 * glm::dot(a, a), glm::dot(b, q) - 0.5 * glm::dot(b, b), glm::dot(d, q) - 0.5 * glm::dot(d, d)};
  const double det = glm::dot(a, glm::cross(b, d));
  if (!(std::abs(det) > 0)) return INFINITY;
  const glm::dvec3 c0 = glm::cross(b, d), c1 = glm::cross(d, a), c2 = glm::cross(a, b);  // columns of adj(A)
  const double inverse_norm = std::sqrt(glm::dot(c0, c0) + glm::dot(c1, c1) + glm::dot(c2, c2)) / std::abs(det);
  const double edges = std::sqrt(glm::dot(a, a) + glm::dot(b, b) + glm::dot(d, d));
  const double rounding = 8 * eps * (edges * glm::length(q) + edges * edges);
  const double bound = 2.0 * inverse_norm * (glm::length(r) + rounding) * (1 + 64 * eps);
  return std::isfinite(bound) ? bound : INFINITY;
}

CellSphere cell_sphere(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& p3) {
  constexpr double eps = 0x1p-52;
  CellSphere s;
  s.center = circumcenter(p0, p1, p2, p3);
  s.squared_radius = glm::dot(p0 - s.center, p0 - s.center);
  // With d = center - exact centre, the exact value is |x - center|^2 - |p0 - center|^2 + 2 (x - p0).d,
  // and |x - p0| <= |x - center|_1 + radius; rounding adds at most 3 eps (|x - center|^2 + radius^2).
  const double d = center_error(p0, p1, p2, p3, s.center);
  s.error_slope = 2.0 * d * (1 + 16 * eps);
  s.error_offset = (s.error_slope * std::sqrt(s.squared_radius) + 8 * eps * s.squared_radius) * (1 + 16 * eps);
  if (!std::isfinite(s.error_offset)) s.error_slope = s.error_offset = INFINITY;
  return s;
}

FacetPlanes facet_planes(const TetMesh& t, int cell) {
  const auto& v = t.cells[cell];
  FacetPlanes f;
  for (int i = 0; i < 4; ++i) {
    std::array<int, 3> local{(i + 1) & 3, (i + 2) & 3, (i + 3) & 3};
    std::sort(local.begin(), local.end(), [&](int a, int b) { return v[a] < v[b]; });
    const glm::dvec3& a = t.points[v[local[0]]];
    f.normal[i] = glm::cross(t.points[v[local[1]]] - a, t.points[v[local[2]]] - a);
    f.anchor[i] = static_cast<std::int8_t>(local[0]);
  }
  for (int k = 0; k < 4; ++k) {
    const auto& e = kEvenPermutations[k];
    f.det[k] = glm::dot(glm::cross(f.normal[e[1]], f.normal[e[2]]), f.normal[e[3]]);
  }
  return f;
}

}  // namespace handrig
