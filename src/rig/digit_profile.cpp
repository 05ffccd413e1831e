#include "rig/digit_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace handrig {
namespace {

/// The skin's cut by the plane through `c` square to `n`: per triangle crossing it, the segment
/// where it does, in the plane's coordinates (u along `a`, v along `b`).
struct Cut {
  std::vector<std::array<double, 4>> segments;  // u0, v0, u1, v1
};

Cut cut(const Mesh& mesh, const std::vector<int>& triangles, const glm::dvec3& c, const glm::dvec3& n, const glm::dvec3& a,
        const glm::dvec3& b) {
  Cut out;
  for (const int f : triangles) {
    const auto& t = mesh.triangles[f];
    const glm::dvec3 p[3] = {mesh.positions[t[0]] - c, mesh.positions[t[1]] - c, mesh.positions[t[2]] - c};
    const double d[3] = {glm::dot(p[0], n), glm::dot(p[1], n), glm::dot(p[2], n)};
    glm::dvec3 ends[2];
    int found = 0;
    for (int k = 0; k < 3 && found < 2; ++k) {
      const int l = (k + 1) % 3;
      if ((d[k] >= 0) == (d[l] >= 0)) continue;
      const double t01 = d[k] / (d[k] - d[l]);
      ends[found++] = p[k] + (p[l] - p[k]) * t01;
    }
    if (found == 2) out.segments.push_back({glm::dot(ends[0], a), glm::dot(ends[0], b), glm::dot(ends[1], a), glm::dot(ends[1], b)});
  }
  return out;
}

/// The distance from the plane's origin to the first crossing of the ray along +b (`sign` 1) or
/// -b (`sign` -1) in the plane, taking coordinates (u, v) or, with `swap`, (v, u); -1 for none.
double first_hit(const Cut& cut, double sign, bool swap) {
  double best = INFINITY;
  for (const auto& s : cut.segments) {
    const double u0 = swap ? s[1] : s[0], v0 = swap ? s[0] : s[1], u1 = swap ? s[3] : s[2], v1 = swap ? s[2] : s[3];
    if ((u0 >= 0) == (u1 >= 0)) continue;
    const double v = sign * (v0 + (v1 - v0) * u0 / (u0 - u1));
    if (v > 0) best = std::min(best, v);
  }
  return std::isfinite(best) ? best : -1;
}

/// The triangles in a uniform grid of cubes `cell` wide, each in every cube its box overlaps, so
/// that a cut looks only at the triangles near its plane and its centre.
class TriangleGrid {
 public:
  TriangleGrid(const Mesh& mesh, const std::vector<int>& triangles, double cell) : cell_(cell), seen_(mesh.triangles.size(), -1) {
    for (const int f : triangles) {
      glm::dvec3 lo(INFINITY), hi(-INFINITY);
      for (const int v : mesh.triangles[f]) lo = glm::min(lo, mesh.positions[v]), hi = glm::max(hi, mesh.positions[v]);
      const glm::ivec3 a = index(lo), b = index(hi);
      for (int x = a.x; x <= b.x; ++x)
        for (int y = a.y; y <= b.y; ++y)
          for (int z = a.z; z <= b.z; ++z) cells_[key({x, y, z})].push_back(f);
    }
  }

  /// The triangles in the cubes within `reach` of `c` (along each axis) that the plane through `c`
  /// square to `n` passes through or near; `stamp` a number not used before.
  std::vector<int> near(const glm::dvec3& c, const glm::dvec3& n, double reach, int stamp) {
    std::vector<int> out;
    const glm::ivec3 a = index(c - glm::dvec3(reach)), b = index(c + glm::dvec3(reach));
    const double slack = 0.87 * cell_;  // half a cube's diagonal
    for (int x = a.x; x <= b.x; ++x)
      for (int y = a.y; y <= b.y; ++y)
        for (int z = a.z; z <= b.z; ++z) {
          const glm::dvec3 middle = (glm::dvec3(x, y, z) + 0.5) * cell_;
          if (std::abs(glm::dot(middle - c, n)) > slack) continue;
          const auto it = cells_.find(key({x, y, z}));
          if (it == cells_.end()) continue;
          for (const int f : it->second)
            if (seen_[f] != stamp) seen_[f] = stamp, out.push_back(f);
        }
    return out;
  }

 private:
  glm::ivec3 index(const glm::dvec3& p) const { return glm::ivec3(glm::floor(p / cell_)); }
  static std::int64_t key(const glm::ivec3& i) {
    return (static_cast<std::int64_t>(i.x) & 0x1fffff) | ((static_cast<std::int64_t>(i.y) & 0x1fffff) << 21) |
           ((static_cast<std::int64_t>(i.z) & 0x1fffff) << 42);
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  std::vector<int> seen_;
};

}  // namespace

std::vector<DigitSection> digit_profile(const Mesh& mesh, const DigitProbe& probe) {
  std::vector<DigitSection> out;
  if (!(probe.step > 0) || !(probe.radius > 0) || !(probe.reach > 0)) return out;
  // Only the triangles within the digit's reach of its tip can be cut.
  std::vector<int> near;
  const double limit = probe.reach + 4 * probe.radius;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (const int v : mesh.triangles[f])
      if (glm::distance(mesh.positions[v], probe.tip) < limit) {
        near.push_back(static_cast<int>(f));
        break;
      }
  // A cut sees the skin within four digit radii of its centre.
  const double sight = 4 * probe.radius;
  TriangleGrid grid(mesh, near, 0.5 * probe.radius);
  int stamp = 0;
  // How far back the direction is taken from: about a digit's width, so that a coarse skin's
  // jitter does not turn it.
  const int baseline = std::max(2, static_cast<int>(std::lround(probe.radius / probe.step)));
  glm::dvec3 along = -probe.inward;
  glm::dvec3 centre = probe.tip - along * probe.step;
  bool entered = false, left_digit = false;
  for (double s = probe.step; s <= probe.reach; s += probe.step) {
    const glm::dvec3 b = glm::normalize(probe.back - along * glm::dot(probe.back, along));
    const glm::dvec3 a = glm::cross(b, along);
    const Cut here = cut(mesh, grid.near(centre, along, sight, stamp++), centre, along, a, b);
    DigitSection section;
    section.s = s;
    section.along = along;
    section.back = b;
    section.origin = centre;
    section.dorsal = first_hit(here, 1, false);
    section.palmar = first_hit(here, -1, false);
    section.right = first_hit(here, 1, true);
    section.left = first_hit(here, -1, true);
    // Within the digit from the first cut that meets both its sides until the first that does not
    // (the webs); the cuts at the very tip may miss a side.
    const bool across = section.left > 0 && section.right > 0 && section.left + section.right < 3 * probe.radius;
    if (across && !left_digit) entered = true;
    if (!across && entered) left_digit = true;
    section.in_digit = across && !left_digit;
    // Re-centred between the skin on either side while within the digit (a ray that leaves the
    // digit's skin and meets other skin farther off does not count); beyond, straight on.
    const bool through = section.dorsal > 0 && section.palmar > 0 && section.dorsal + section.palmar < 3 * probe.radius;
    if (probe.straight) {
      section.centre = centre;
      out.push_back(section);
      centre -= along * probe.step;
      continue;
    }
    if (!left_digit && through) centre += b * (0.5 * (section.dorsal - section.palmar));
    if (section.in_digit) centre += a * (0.5 * (section.right - section.left));
    section.centre = centre;
    out.push_back(section);
    // The digit's way from the cuts a digit's width back, while the cuts follow it.
    if (!left_digit && out.size() > static_cast<std::size_t>(baseline)) {
      const glm::dvec3 way = out[out.size() - 1 - baseline].centre - centre;
      if (glm::length(way) > 0) along = glm::normalize(way);
    }
    centre -= along * probe.step;
  }
  return out;
}

}  // namespace handrig
