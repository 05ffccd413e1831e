#include "quality/bent_volume.h"

#include "quality/region_volume.h"

namespace handrig::quality {

double signed_volume(const Mesh& mesh, std::span<const glm::dvec3> positions) {
  double volume = 0;
  for (const auto& t : mesh.triangles) volume += glm::dot(positions[t[0]], glm::cross(positions[t[1]], positions[t[2]]));
  return volume / 6;
}

double bent_volume_change(const Mesh& rest, std::span<const glm::dvec3> posed, const BoneLayout& bones, const std::vector<int>& segments) {
  const double segments_rest = region_volume(rest, rest.positions, bones, segments);
  if (segments_rest == 0) return 0;
  return (signed_volume(rest, posed) - signed_volume(rest, rest.positions)) / segments_rest;
}

}  // namespace handrig::quality
