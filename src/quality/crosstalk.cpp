#include "quality/crosstalk.h"

#include <algorithm>
#include <cmath>

namespace handrig::quality {

Displacement largest_displacement(std::span<const glm::dvec3> rest, std::span<const glm::dvec3> posed, const std::vector<int>& vertices) {
  Displacement largest;
  for (const int v : vertices)
    if (const double d = glm::distance(rest[v], posed[v]); d > largest.distance) largest = {d, v};
  return largest;
}

DigitSkin digit_skin(const Mesh& rest, const BoneLayout& bones, const Skeleton& skeleton, const std::vector<int>& digit,
                     const std::vector<Crotch>& crotches, const std::vector<int>& digits, int except, double margin) {
  DigitSkin out;
  for (std::size_t v = 0; v < rest.vertex_count(); ++v) {
    const int d = digit[v], j = bones.owner[v];
    if (d == except || std::find(digits.begin(), digits.end(), d) == digits.end() || j < 0 || skeleton.depth(j) < 2) continue;
    double web = -INFINITY;  // how far along the proximal bone this digit's webs reach
    if (skeleton.depth(j) == 2)
      for (const Crotch& c : crotches) {
        if (c.digit_a == d) web = std::max(web, c.level_a);
        if (c.digit_b == d) web = std::max(web, c.level_b);
      }
    const double length = glm::distance(bones.tips[j], skeleton.joint(j).center);
    const bool beyond = along_bone(bones, j, rest.positions[v]) > web + margin / length;
    (beyond ? out.beyond_webs : out.webs).push_back(static_cast<int>(v));
  }
  return out;
}

}  // namespace handrig::quality
