#include "render/overlay_instances.h"

#include <cmath>

namespace handrig::render {
namespace {

std::array<float, 4> xyzw(const glm::dvec3& p, double w) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), static_cast<float>(w)};
}

/// Linear colour and the marks the shaders decode: highlight 1, flag 2.
std::array<float, 4> rgba(const Rgb& c, bool highlight, bool flag = false) {
  const auto l = to_linear(c);
  return {l[0], l[1], l[2], (highlight ? 1.0f : 0.0f) + (flag ? 2.0f : 0.0f)};
}

bool in_range(int i, std::size_t n) { return i >= 0 && static_cast<std::size_t>(i) < n; }

void add_polylines(const Scene& scene, OverlayInstances& out) {
  for (const auto& line : scene.polylines) {
    const auto color = rgba(palette::wrinkle_line, line.selected);
    const std::size_t n = line.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      out.spheres.push_back({xyzw(line.points[i], line.radius), color});
      const bool last = i + 1 == n;
      if (last && !(line.closed && n > 2)) continue;
      const glm::dvec3& next = line.points[last ? 0 : i + 1];
      out.tubes.push_back({xyzw(line.points[i], line.radius), xyzw(next, line.radius), color});
    }
    for (int m : line.marked)
      if (in_range(m, n)) out.spheres.push_back({xyzw(line.points[m], line.marker_radius), rgba(palette::marker, line.selected)});
  }
}

void add_skeleton(const Skeleton& sk, OverlayInstances& out) {
  const int joints = static_cast<int>(sk.joints.size());
  for (int j = 0; j < joints; ++j) {
    out.spheres.push_back({xyzw(sk.joints[j], sk.joint_radius), rgba(palette::joint, j == sk.selected)});
    const int p = j < static_cast<int>(sk.parents.size()) ? sk.parents[j] : -1;
    if (p < 0 || p >= joints) continue;
    out.tubes.push_back({xyzw(sk.joints[p], 0.55 * sk.joint_radius), xyzw(sk.joints[j], 0.25 * sk.joint_radius),
                         rgba(palette::bone, false)});
  }
}

void add_cage(const Cage& cage, OverlayInstances& out) {
  const auto color = rgba(palette::cage, false);
  for (const glm::dvec3& c : cage.corners) out.spheres.push_back({xyzw(c, 2.5 * cage.radius), color});
  const std::size_t n = cage.corners.size();
  for (const auto& [a, b] : cage.edges)
    if (in_range(a, n) && in_range(b, n))
      out.tubes.push_back({xyzw(cage.corners[a], cage.radius), xyzw(cage.corners[b], cage.radius), color});
}

}  // namespace

std::array<float, 3> to_linear(const Rgb& c) {
  return {std::pow(c.r, 2.2f), std::pow(c.g, 2.2f), std::pow(c.b, 2.2f)};
}

void overlay_instances(const Scene& scene, OverlayInstances& out) {
  out.spheres.clear();
  out.tubes.clear();
  for (const auto& s : scene.spheres)
    out.spheres.push_back({xyzw(s.center, s.radius), rgba(palette::of(s.kind), s.selected, s.flagged)});
  add_polylines(scene, out);
  add_skeleton(scene.skeleton, out);
  add_cage(scene.cage, out);
}

OverlayInstances overlay_instances(const Scene& scene) {
  OverlayInstances out;
  overlay_instances(scene, out);
  return out;
}

}  // namespace handrig::render
