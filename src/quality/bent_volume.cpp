#include "quality/bent_volume.h"

#include "mesh/mesh_queries.h"
#include "rig/segment_volume.h"

namespace handrig::quality {

double bent_volume_change(const Mesh& rest, std::span<const glm::dvec3> posed, const BoneLayout& bones, const std::vector<int>& segments) {
  const double segments_rest = segments_rest_volume(rest, bones, segments);
  if (segments_rest == 0) return 0;
  return (enclosed_volume(rest, posed) - enclosed_volume(rest)) / segments_rest;
}

}  // namespace handrig::quality
