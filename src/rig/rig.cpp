#include "rig/rig.h"

namespace handrig {

double centimetres_per_unit(const std::string& units) {
  if (units == "m") return 100.0;
  if (units == "mm") return 0.1;
  if (units == "in") return 2.54;
  return 1.0;
}

double evaluate_curve(const InflationCurve& curve, double angle) {
  if (angle <= curve.front().first) return curve.front().second;
  if (angle >= curve.back().first) return curve.back().second;
  std::size_t k = 1;
  while (curve[k].first < angle) ++k;
  const auto [a0, w0] = curve[k - 1];
  const auto [a1, w1] = curve[k];
  return w0 + (w1 - w0) * (angle - a0) / (a1 - a0);
}

std::optional<int> Rig::point_index(int id) const {
  for (std::size_t k = 0; k < points.size(); ++k)
    if (points[k].id == id) return static_cast<int>(k);
  return std::nullopt;
}

std::optional<int> Rig::wrinkle_index(const std::string& name) const {
  for (std::size_t k = 0; k < wrinkles.size(); ++k)
    if (wrinkles[k].name == name) return static_cast<int>(k);
  return std::nullopt;
}

std::vector<ControlPoint> Rig::control_points() const {
  std::vector<ControlPoint> out;
  out.reserve(points.size());
  for (const RigPoint& p : points) out.push_back({p.position, p.kind, p.weight, p.vertex});
  return out;
}

bool operator==(const Rig& a, const Rig& b) {
  return a.mesh_path == b.mesh_path && a.mesh_name == b.mesh_name && a.up_axis == b.up_axis && a.units == b.units &&
         a.left == b.left && a.dffd.degree == b.dffd.degree && a.dffd.cage.enabled == b.dffd.cage.enabled &&
         a.dffd.cage.scale == b.dffd.cage.scale && a.points == b.points && a.skeleton == b.skeleton &&
         a.wrinkles == b.wrinkles && a.pose == b.pose;
}

}  // namespace handrig
