#include "rig/digit_tip_caps.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dffd/vertex_index.h"
#include "mesh/mesh_queries.h"

namespace handrig {

std::vector<TipCapPoint> digit_tip_caps(const Mesh& mesh, const Skeleton& skeleton, const BoneLayout& bones,
                                        std::span<const double> radii, double offset, double spacing) {
  std::vector<TipCapPoint> out;
  if (!(spacing > 0) || mesh.positions.empty()) return out;
  std::vector<bool> has_child(skeleton.size(), false);
  for (int j = 0; j < static_cast<int>(skeleton.size()); ++j)
    if (skeleton.joint(j).parent >= 0) has_child[skeleton.joint(j).parent] = true;
  const VertexIndex index(mesh.positions);
  const MeshInsideTest inside(mesh);
  std::vector<int> near;
  for (int j = 0; j < static_cast<int>(skeleton.size()); ++j) {
    if (has_child[j] || skeleton.joint(j).parent < 0) continue;
    const glm::dvec3 tip = bones.tips[j], base = skeleton.joint(j).center;
    if (!(glm::distance(tip, base) > 0)) continue;
    const glm::dvec3 d = glm::normalize(tip - base);
    const double r = std::min(radii[j], 0.5 * glm::distance(tip, base));
    const glm::dvec3 centre = tip - d * r;
    const double reach = r + offset;
    const glm::dvec3 e1 = glm::normalize(std::abs(d.x) < 0.9 ? glm::cross(d, glm::dvec3{1, 0, 0}) : glm::cross(d, glm::dvec3{0, 1, 0}));
    const glm::dvec3 e2 = glm::cross(d, e1);
    std::vector<glm::dvec3> rays{d};
    for (const double polar : {35.0, 70.0}) {
      const double t = polar * std::numbers::pi / 180;
      const int n = std::max(3, static_cast<int>(std::lround(2 * std::numbers::pi * reach * std::sin(t) / spacing)));
      for (int k = 0; k < n; ++k) {
        const double a = 2 * std::numbers::pi * k / n;
        rays.push_back(d * std::cos(t) + (e1 * std::cos(a) + e2 * std::sin(a)) * std::sin(t));
      }
    }
    for (const glm::dvec3& ray : rays) {
      glm::dvec3 p = centre + ray * reach;
      for (int step = 0; step < 8 && inside.contains(p); ++step) p += ray * offset;
      if (inside.contains(p)) continue;
      // Its own tip's skin must be the nearest within the cap's reach.
      near.clear();
      index.in_ball(p, 4 * reach * reach, near);
      double nearest = INFINITY;
      int owner = -1;
      for (const int v : near)
        if (const double dist = glm::distance(p, mesh.positions[v]); dist < nearest) nearest = dist, owner = bones.owner[v];
      if (owner != j) continue;
      out.push_back({p, j});
    }
  }
  return out;
}

}  // namespace handrig
