#include "bench/quality/measures.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace handrig::quality {

int non_finite_vertices(std::span<const Vec3> posed) {
  return static_cast<int>(std::count_if(posed.begin(), posed.end(), [](const Vec3& p) { return !is_finite(p); }));
}

Flips turned_over_faces(const Mesh& rest, std::span<const Vec3> posed, const BoneLayout& bones,
                        const std::vector<Rigid>& world, const std::vector<int>& bent_joints, double crease_radius) {
  Flips flips;
  for (const auto& t : rest.triangles) {
    const Vec3 n0 = cross(rest.positions[t[1]] - rest.positions[t[0]], rest.positions[t[2]] - rest.positions[t[0]]);
    const Vec3 n1 = cross(posed[t[1]] - posed[t[0]], posed[t[2]] - posed[t[0]]);
    const int owner = bones.owner[t[0]];
    const Vec3 expected = owner < 0 ? n0 : world[owner].rotation * n0;
    if (dot(n1, expected) >= 0) continue;
    ++flips.count;
    const Vec3 centre = (rest.positions[t[0]] + rest.positions[t[1]] + rest.positions[t[2]]) / 3.0;
    double nearest = INFINITY;
    for (const int j : bent_joints) {
      for (const BoneSegment& s : bones.segments)
        if (s.joint == j) nearest = std::min(nearest, distance(centre, s.a));
    }
    if (nearest > crease_radius) ++flips.away_from_creases;
  }
  return flips;
}

double region_volume(const Mesh& mesh, std::span<const Vec3> positions, const BoneLayout& bones,
                     const std::vector<int>& joints) {
  const auto in = [&](int v) { return std::find(joints.begin(), joints.end(), bones.owner[v]) != joints.end(); };
  std::map<std::pair<int, int>, int> edges;  // directed edge -> count in the region
  double volume = 0;
  for (const auto& t : mesh.triangles) {
    if (!in(t[0]) || !in(t[1]) || !in(t[2])) continue;
    volume += dot(positions[t[0]], cross(positions[t[1]], positions[t[2]])) / 6;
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
  std::map<int, std::pair<Vec3, int>> centroid;
  for (const auto& [a, b] : boundary) {
    auto& c = centroid[find(a)];
    c.first += positions[a];
    ++c.second;
  }
  for (const auto& [a, b] : boundary) {
    const auto& c = centroid[find(a)];
    const Vec3 q = c.first / c.second;
    volume += dot(positions[b], cross(positions[a], q)) / 6;  // the cap triangle (b, a, q)
  }
  return volume;
}

Displacement largest_displacement(std::span<const Vec3> rest, std::span<const Vec3> posed, const BoneLayout& bones,
                                  const std::vector<int>& joints, double from) {
  Displacement largest;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    const int j = bones.owner[v];
    if (std::find(joints.begin(), joints.end(), j) == joints.end()) continue;
    bool beyond = from <= 0;
    for (const BoneSegment& s : bones.segments)
      if (s.joint == j && dot(rest[v] - s.a, s.b - s.a) >= from * dot(s.b - s.a, s.b - s.a)) beyond = true;
    const double d = distance(rest[v], posed[v]);
    if (beyond && d > largest.distance) largest = {d, static_cast<int>(v)};
  }
  return largest;
}

}  // namespace handrig::quality
