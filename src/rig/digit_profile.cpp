#include "rig/digit_profile.h"

#include <algorithm>
#include <cmath>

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
  // How far back the direction is taken from: about a digit's width, so that a coarse skin's
  // jitter does not turn it.
  const int baseline = std::max(2, static_cast<int>(std::lround(probe.radius / probe.step)));
  glm::dvec3 along = -probe.inward;
  glm::dvec3 centre = probe.tip - along * probe.step;
  bool entered = false, left_digit = false;
  for (double s = probe.step; s <= probe.reach; s += probe.step) {
    const glm::dvec3 b = glm::normalize(probe.back - along * glm::dot(probe.back, along));
    const glm::dvec3 a = glm::cross(b, along);
    const Cut here = cut(mesh, near, centre, along, a, b);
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
    // Re-centred between the skin on either side while within the digit; beyond, straight on.
    if (!left_digit && section.dorsal > 0 && section.palmar > 0) centre += b * (0.5 * (section.dorsal - section.palmar));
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
