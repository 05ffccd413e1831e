#include "quality/web_crotches.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace handrig::quality {

double along_bone(const BoneLayout& bones, int j, const glm::dvec3& p) {
  double t = -INFINITY;
  for (const BoneSegment& s : bones.segments)
    if (s.joint == j) t = std::max(t, glm::dot(p - s.a, s.b - s.a) / glm::dot(s.b - s.a, s.b - s.a));
  return t;
}

std::vector<Crotch> web_crotches(const Mesh& rest, const BoneLayout& bones, const Skeleton& skeleton,
                                 const std::vector<int>& digit, const std::vector<int>& digits) {
  const auto member = [&](int v) { return std::find(digits.begin(), digits.end(), digit[v]) != digits.end(); };
  std::map<std::pair<int, int>, Crotch> webs;
  std::map<std::pair<int, int>, double> highest;
  for (const auto& t : rest.triangles) {
    int a = -1, b = -1;
    for (const int k : t) {
      if (!member(k)) continue;
      if (a < 0) a = digit[k];
      else if (digit[k] != a) b = digit[k];
    }
    if (b < 0) continue;  // not a triangle of the seam between two digits
    Crotch& c = webs[std::minmax(a, b)];
    c.digit_a = std::min(a, b), c.digit_b = std::max(a, b);
    for (const int k : t) {
      const int j = bones.owner[k];
      if (!member(k) || j < 0 || skeleton.depth(j) != 2) continue;  // the digit's proximal bone
      const double level = along_bone(bones, j, rest.positions[k]);
      double& mine = digit[k] == c.digit_a ? c.level_a : c.level_b;
      mine = std::max(mine, level);
      double& top = highest[std::minmax(a, b)];
      if (c.vertex < 0 || level > top) c.vertex = k, top = level;
    }
  }
  std::vector<Crotch> out;
  for (const auto& [pair, c] : webs)
    if (c.vertex >= 0) out.push_back(c);
  return out;
}

std::vector<Crease> creases(const Mesh& rest, const Skeleton& skeleton, const BoneLayout& bones, const std::vector<Crotch>& crotches,
                            const std::vector<int>& joints, double radius) {
  std::vector<Crease> out;
  for (const int j : joints) {
    double sum = 0;
    int n = 0;
    for (std::size_t v = 0; v < bones.owner.size(); ++v)
      if (bones.owner[v] == j) sum += bones.owner_distance[v], ++n;
    out.push_back({skeleton.joint(j).center, radius + (n ? sum / n : 0.0)});
    if (skeleton.depth(j) != 2) continue;
    const int d = skeleton.joint(j).parent;  // the digit a proximal joint's finger hangs from
    for (const Crotch& c : crotches)
      if (c.digit_a == d || c.digit_b == d) out.push_back({rest.positions[c.vertex], radius});
  }
  return out;
}

}  // namespace handrig::quality
