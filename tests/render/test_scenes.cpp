#include "test_scenes.h"

#include <algorithm>
#include <cmath>

#include "mesh/primitives.h"

namespace handrig::render::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Rotates `p` about the x axis through (0, y0, 0) by `deg`; positive bends +y towards -z.
glm::dvec3 rotate_about_x(const glm::dvec3& p, double y0, double deg) {
  const double a = -deg * kPi / 180, c = std::cos(a), s = std::sin(a);
  const double y = p.y - y0, z = p.z;
  return {p.x, y0 + c * y - s * z, s * y + c * z};
}

/// The bend of the point at rest height y: each knuckle turns what is above it, blended over
/// 0.8 cm so that the skin creases smoothly.
glm::dvec3 bend(const glm::dvec3& p, double rest_y, double bend_deg) {
  auto weight = [&](double knuckle) { return std::clamp((rest_y - knuckle + 0.4) / 0.8, 0.0, 1.0); };
  glm::dvec3 q = p;
  q = rotate_about_x(q, 5.0, bend_deg * weight(5.0));
  q = rotate_about_x(q, 2.5, bend_deg * weight(2.5));
  return q;
}

}  // namespace

Mesh bent_finger(double bend_deg) {
  Mesh m = make_capsule(0.9, 7.0, 8, 28, 40);
  for (auto& p : m.positions) p = bend(p, p.y, bend_deg);
  return m;
}

glm::dvec3 bent_axis_point(double y, double bend_deg) { return bend({0, y, 0}, y, bend_deg); }

Skin skin_of(const Mesh& mesh) {
  Skin s;
  s.positions = mesh.positions;
  s.triangles = mesh.triangles;
  s.topology_version = 1;
  s.positions_version = 1;
  return s;
}

Scene finger_scene(double bend_deg) {
  Scene scene;
  const Mesh finger = bent_finger(bend_deg);
  scene.skin = skin_of(finger);

  // Control points: on the skin round the finger at a few heights (bent with it).
  auto on_skin = [&](double y, double angle_deg, double lift) {
    const double a = angle_deg * kPi / 180, r = 0.9 + lift;
    return bend({r * std::cos(a), y, r * std::sin(a)}, y, bend_deg);
  };
  for (double y : {1.0, 4.0, 6.5})
    for (double angle : {90.0, 180.0, 0.0})
      scene.spheres.push_back({on_skin(y, angle, 0.0), 0.16, SphereKind::standard});
  scene.spheres.push_back({on_skin(3.75, 90, 0.0), 0.16, SphereKind::constraint});
  scene.spheres.push_back({on_skin(1.5, 45, 0.0), 0.16, SphereKind::constraint, true});
  scene.spheres.push_back({on_skin(3.75, -90, 0.6), 0.26, SphereKind::inflation});

  // The wrinkle line round the first knuckle, just outside the skin.
  Polyline wrinkle;
  wrinkle.closed = true;
  for (int i = 0; i < 16; ++i) wrinkle.points.push_back(on_skin(2.5, 360.0 * i / 16, 0.03));
  wrinkle.marked = {0, 8};  // the axis points, either side of the finger
  scene.polylines.push_back(wrinkle);

  scene.skeleton.joints = {bent_axis_point(-0.6, bend_deg), bent_axis_point(2.5, bend_deg),
                           bent_axis_point(5.0, bend_deg), bent_axis_point(7.2, bend_deg)};
  scene.skeleton.parents = {-1, 0, 1, 2};
  scene.skeleton.joint_radius = 0.22;
  scene.skeleton.selected = 1;
  return scene;
}

std::vector<float> heat_around(const Mesh& mesh, const glm::dvec3& peak, double radius) {
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < mesh.positions.size(); ++i)
    if (glm::distance(mesh.positions[i], peak) < glm::distance(mesh.positions[nearest], peak)) nearest = i;
  const glm::dvec3 centre = mesh.positions[nearest];
  std::vector<float> heat(mesh.positions.size());
  for (std::size_t i = 0; i < heat.size(); ++i) {
    const double t = std::clamp(1 - glm::distance(mesh.positions[i], centre) / radius, 0.0, 1.0);
    heat[i] = static_cast<float>(t * t * (3 - 2 * t));
  }
  return heat;
}

}  // namespace handrig::render::testing
