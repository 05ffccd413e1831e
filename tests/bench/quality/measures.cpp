#include "bench/quality/measures.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "dffd/finite.h"

namespace handrig::quality {

int non_finite_vertices(std::span<const glm::dvec3> posed) {
  return static_cast<int>(std::count_if(posed.begin(), posed.end(), [](const glm::dvec3& p) { return !is_finite(p); }));
}

Flips turned_over_faces(const Mesh& rest, std::span<const glm::dvec3> posed, const BoneLayout& bones,
                        const std::vector<Rigid>& world, const std::vector<glm::dvec3>& crease_centres, double crease_radius) {
  Flips flips;
  for (const auto& t : rest.triangles) {
    const glm::dvec3 n0 = glm::cross(rest.positions[t[1]] - rest.positions[t[0]], rest.positions[t[2]] - rest.positions[t[0]]);
    const glm::dvec3 n1 = glm::cross(posed[t[1]] - posed[t[0]], posed[t[2]] - posed[t[0]]);
    const int owner = bones.owner[t[0]];
    const glm::dvec3 expected = owner < 0 ? n0 : world[owner].rotation * n0;
    if (glm::dot(n1, expected) >= 0) continue;
    ++flips.count;
    const glm::dvec3 centre = (rest.positions[t[0]] + rest.positions[t[1]] + rest.positions[t[2]]) * (1.0 / 3.0);
    double nearest = INFINITY;
    for (const glm::dvec3& c : crease_centres) nearest = std::min(nearest, glm::distance(centre, c));
    if (nearest > crease_radius) ++flips.away_from_creases;
  }
  return flips;
}

double region_volume(const Mesh& mesh, std::span<const glm::dvec3> positions, const BoneLayout& bones,
                     const std::vector<int>& joints) {
  const auto in = [&](int v) { return std::find(joints.begin(), joints.end(), bones.owner[v]) != joints.end(); };
  std::map<std::pair<int, int>, int> edges;  // directed edge -> count in the region
  double volume = 0;
  for (const auto& t : mesh.triangles) {
    if (!in(t[0]) || !in(t[1]) || !in(t[2])) continue;
    volume += glm::dot(positions[t[0]], glm::cross(positions[t[1]], positions[t[2]])) / 6;
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  // Boundary edges have no twin in the region; their loops are closed by fans from their centroids.
  std::vector<std::pair<int, int>> boundary;
  for (const auto& [e, count] : edges)
    if (!edges.count({e.second, e.first})) boundary.push_back(e);
  std::map<int, int> parent;
  const auto find = [&](int v) {
    if (!parent.count(v)) parent[v] = v;
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& [a, b] : boundary) parent[find(a)] = find(b);
  std::map<int, std::pair<glm::dvec3, int>> centroid;
  for (const auto& [a, b] : boundary) {
    auto& c = centroid[find(a)];
    c.first += positions[a];
    ++c.second;
  }
  for (const auto& [a, b] : boundary) {
    const auto& c = centroid[find(a)];
    const glm::dvec3 q = c.first * (1.0 / c.second);
    volume += glm::dot(positions[b], glm::cross(positions[a], q)) / 6;  // the cap triangle (b, a, q)
  }
  return volume;
}

Displacement largest_displacement(std::span<const glm::dvec3> rest, std::span<const glm::dvec3> posed, const std::vector<int>& vertices) {
  Displacement largest;
  for (const int v : vertices)
    if (const double d = glm::distance(rest[v], posed[v]); d > largest.distance) largest = {d, v};
  return largest;
}

double along_bone(const BoneLayout& bones, int j, const glm::dvec3& p) {
  double t = -INFINITY;
  for (const BoneSegment& s : bones.segments)
    if (s.joint == j) t = std::max(t, glm::dot(p - s.a, s.b - s.a) / glm::dot(s.b - s.a, s.b - s.a));
  return t;
}

std::vector<Crotch> web_crotches(const Mesh& rest, const BoneLayout& bones, const Skeleton& skeleton,
                                 const std::vector<int>& digit, const std::vector<int>& fingers) {
  const auto finger = [&](int v) { return std::find(fingers.begin(), fingers.end(), digit[v]) != fingers.end(); };
  std::map<std::pair<int, int>, Crotch> webs;
  std::map<std::pair<int, int>, double> highest;
  for (const auto& t : rest.triangles) {
    int a = -1, b = -1;
    for (const int k : t) {
      if (!finger(k)) continue;
      if (a < 0) a = digit[k];
      else if (digit[k] != a) b = digit[k];
    }
    if (b < 0) continue;  // not a triangle of the seam between two fingers
    Crotch& c = webs[std::minmax(a, b)];
    c.digit_a = std::min(a, b), c.digit_b = std::max(a, b);
    for (const int k : t) {
      const int j = bones.owner[k];
      if (!finger(k) || skeleton.depth(j) != 2) continue;  // the finger's proximal bone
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

std::vector<glm::dvec3> crease_centres(const Mesh& rest, const Skeleton& skeleton, const std::vector<Crotch>& crotches,
                                 const std::vector<int>& joints) {
  std::vector<glm::dvec3> out;
  for (const int j : joints) {
    out.push_back(skeleton.joint(j).center);
    if (skeleton.depth(j) != 2) continue;
    const int d = skeleton.joint(j).parent;  // the digit a proximal joint's finger hangs from
    for (const Crotch& c : crotches)
      if (c.digit_a == d || c.digit_b == d) out.push_back(rest.positions[c.vertex]);
  }
  return out;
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
