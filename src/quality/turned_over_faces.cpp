#include "quality/turned_over_faces.h"

#include <algorithm>
#include <cmath>

namespace handrig::quality {

Flips turned_over_faces(const Mesh& rest, std::span<const glm::dvec3> posed, const BoneLayout& bones,
                        const std::vector<Rigid>& world, const std::vector<Crease>& creases) {
  Flips flips;
  for (std::size_t f = 0; f < rest.triangles.size(); ++f) {
    const auto& t = rest.triangles[f];
    const glm::dvec3 n0 = glm::cross(rest.positions[t[1]] - rest.positions[t[0]], rest.positions[t[2]] - rest.positions[t[0]]);
    const glm::dvec3 n1 = glm::cross(posed[t[1]] - posed[t[0]], posed[t[2]] - posed[t[0]]);
    const int owner = bones.owner[t[0]];
    const glm::dvec3 expected = owner < 0 ? n0 : world[owner].rotation * n0;
    if (glm::dot(n1, expected) >= 0) continue;
    ++flips.count;
    flips.faces.push_back(static_cast<int>(f));
    const glm::dvec3 centre = (rest.positions[t[0]] + rest.positions[t[1]] + rest.positions[t[2]]) * (1.0 / 3.0);
    if (std::none_of(creases.begin(), creases.end(), [&](const Crease& c) { return glm::distance(centre, c.centre) <= c.radius; }))
      ++flips.away_from_creases;
  }
  return flips;
}

}  // namespace handrig::quality
