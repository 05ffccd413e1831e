#include "render/overlay_instances.h"

#include <cmath>

namespace handrig::render {
namespace {

std::array<float, 4> xyzw(const Vec3& p, double w) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), static_cast<float>(w)};
}

std::array<float, 4> rgba(const Rgb& c, bool highlight) {
  const auto l = to_linear(c);
  return {l[0], l[1], l[2], highlight ? 1.0f : 0.0f};
}

}  // namespace

std::array<float, 3> to_linear(const Rgb& c) {
  return {std::pow(c.r, 2.2f), std::pow(c.g, 2.2f), std::pow(c.b, 2.2f)};
}

OverlayInstances overlay_instances(const Scene& scene) {
  OverlayInstances out;
  for (const auto& s : scene.spheres)
    out.spheres.push_back({xyzw(s.center, s.radius), rgba(palette::of(s.kind), s.selected)});

  for (const auto& line : scene.polylines) {
    const auto color = rgba(palette::wrinkle_line, line.selected);
    const std::size_t n = line.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      out.spheres.push_back({xyzw(line.points[i], line.radius), color});
      const bool last = i + 1 == n;
      if (last && !(line.closed && n > 2)) continue;
      const Vec3& next = line.points[last ? 0 : i + 1];
      out.tubes.push_back({xyzw(line.points[i], line.radius), xyzw(next, line.radius), color});
    }
    for (int m : line.marked)
      if (m >= 0 && static_cast<std::size_t>(m) < n)
        out.spheres.push_back({xyzw(line.points[m], line.marker_radius), rgba(palette::marker, line.selected)});
  }

  const auto& sk = scene.skeleton;
  const int joints = static_cast<int>(sk.joints.size());
  for (int j = 0; j < joints; ++j) {
    const bool selected = j == sk.selected;
    out.spheres.push_back({xyzw(sk.joints[j], sk.joint_radius), rgba(palette::joint, selected)});
    const int p = j < static_cast<int>(sk.parents.size()) ? sk.parents[j] : -1;
    if (p < 0 || p >= joints) continue;
    out.tubes.push_back({xyzw(sk.joints[p], 0.55 * sk.joint_radius), xyzw(sk.joints[j], 0.25 * sk.joint_radius),
                         rgba(palette::bone, false)});
  }
  return out;
}

}  // namespace handrig::render
