#include "rig/segment_volume.h"

#include <algorithm>

namespace handrig {

double segments_rest_volume(const Mesh& mesh, const BoneLayout& bones, const std::vector<int>& segments) {
  const auto& x = mesh.positions;
  double volume = 0;
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 centre = (x[t[0]] + x[t[1]] + x[t[2]]) * (1.0 / 3.0);
    const glm::dvec3 area = glm::cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]) * 0.5;  // along the normal
    for (const int v : t) {
      const int j = bones.owner[v];
      if (std::find(segments.begin(), segments.end(), j) == segments.end()) continue;
      const BoneSegment* nearest = nullptr;
      for (const BoneSegment& s : bones.segments)
        if (s.joint == j && (!nearest || segment_distance(s, centre) < segment_distance(*nearest, centre))) nearest = &s;
      if (!nearest) continue;
      // (x - P(x)) / 2 is affine in x, so its flux through a flat face is the face's area vector
      // times its value at the centroid. A bone of no length: (x - a) / 3, of divergence 1 too.
      const glm::dvec3 along = nearest->b - nearest->a;
      const double length2 = glm::dot(along, along);
      const glm::dvec3 off = centre - nearest->a;
      const glm::dvec3 field = length2 > 0 ? (off - along * (glm::dot(off, along) / length2)) * 0.5 : off * (1.0 / 3.0);
      volume += glm::dot(area, field) / 3;
    }
  }
  return volume;
}

}  // namespace handrig
