// The orbit camera's basis and matrices, and the named views.
#include "view/camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

#include "dffd/box3.h"
#include "dffd/finite.h"

namespace handrig::view {
namespace {

struct ViewAngles {
  NamedView view;
  const char* name;
  double yaw_deg, pitch_deg;
};

constexpr std::array<ViewAngles, 5> kViews{{
    {NamedView::front, "front", 180, 90},
    {NamedView::back, "back", 0, 0},
    {NamedView::palm, "palm", 180, 0},
    {NamedView::side, "side", -90, 0},
    {NamedView::three_quarter, "three-quarter", -45, 25},
}};

const ViewAngles& angles_of(NamedView view) {
  for (const auto& v : kViews)
    if (v.view == view) return v;
  throw std::invalid_argument("unknown named view");
}

}  // namespace

glm::dquat Camera::orientation() const {
  return glm::angleAxis(glm::radians(yaw_deg), glm::dvec3{0, 1, 0}) *
         glm::angleAxis(-glm::radians(pitch_deg), glm::dvec3{1, 0, 0});
}

glm::dvec3 Camera::forward() const { return orientation() * glm::dvec3{0, 0, -1}; }

glm::dvec3 Camera::right() const { return orientation() * glm::dvec3{1, 0, 0}; }

glm::dvec3 Camera::up() const { return orientation() * glm::dvec3{0, 1, 0}; }

glm::dvec3 Camera::eye() const { return target - forward() * distance; }

glm::dmat4 Camera::view_matrix() const { return glm::lookAt(eye(), target, up()); }

glm::dmat4 Camera::projection_matrix(double aspect) const {
  if (orthographic) {
    const double h = distance * std::tan(glm::radians(fov_y_deg) / 2);
    return glm::ortho(-h * aspect, h * aspect, -h, h, near_plane, far_plane);
  }
  return glm::perspective(glm::radians(fov_y_deg), aspect, near_plane, far_plane);
}

void Camera::orbit(double dyaw_deg, double dpitch_deg) {
  yaw_deg = std::remainder(yaw_deg + dyaw_deg, 360.0);
  pitch_deg = std::clamp(pitch_deg + dpitch_deg, -90.0, 90.0);
}

void Camera::dolly(double factor) {
  if (!(factor > 0)) throw std::invalid_argument("Camera::dolly: factor must be > 0");
  distance *= factor;
  near_plane *= factor;
  far_plane *= factor;
}

void Camera::pan(double dx, double dy) { target += right() * dx + up() * dy; }

std::vector<std::string> named_view_names() {
  std::vector<std::string> names;
  for (const auto& v : kViews) names.emplace_back(v.name);
  return names;
}

std::string to_string(NamedView view) { return angles_of(view).name; }

std::optional<NamedView> parse_named_view(std::string_view name) {
  if (name == "three_quarter") return NamedView::three_quarter;
  for (const auto& v : kViews)
    if (name == v.name) return v.view;
  return std::nullopt;
}

Box3 bounds_of(std::span<const glm::dvec3> points) {
  Box3 box;
  for (const auto& p : points) box.extend(p);
  return box;
}

Camera frame_box(const Box3& box, NamedView view, double aspect, double fov_y_deg, double margin) {
  if (!(aspect > 0) || !(fov_y_deg > 0 && fov_y_deg < 180) || !(margin >= 0 && margin < 1))
    throw std::invalid_argument("frame_box: aspect must be > 0, fov in (0, 180), margin in [0, 1)");
  Box3 b = box;
  if (b.empty() || !is_finite(b.lo) || !is_finite(b.hi)) b = Box3{{0, 0, 0}, {0, 0, 0}};
  if (b.diagonal() < 1e-9) {
    const glm::dvec3 c = b.center(), h{0.5, 0.5, 0.5};
    b = Box3{c - h, c + h};
  }

  Camera cam;
  cam.target = b.center();
  cam.yaw_deg = angles_of(view).yaw_deg;
  cam.pitch_deg = angles_of(view).pitch_deg;
  cam.fov_y_deg = fov_y_deg;

  const glm::dvec3 r = cam.right(), u = cam.up(), back = -cam.forward();
  const double ty = std::tan(glm::radians(fov_y_deg) / 2) * (1 - margin), tx = ty * aspect;
  const double size = b.diagonal();
  double distance = 0, z_max = -INFINITY, z_min = INFINITY;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner{(k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z};
    const glm::dvec3 o = corner - cam.target;
    const double x = glm::dot(o, r), y = glm::dot(o, u), z = glm::dot(o, back);
    distance = std::max({distance, z + std::abs(x) / tx, z + std::abs(y) / ty});
    z_max = std::max(z_max, z);
    z_min = std::min(z_min, z);
  }
  distance = std::max(distance, z_max + 0.05 * size);
  cam.distance = distance;
  cam.near_plane = std::max((distance - z_max) * 0.5, 1e-3 * size);
  cam.far_plane = distance - z_min + 6 * size;
  return cam;
}

}  // namespace handrig::view
