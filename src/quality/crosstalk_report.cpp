#include "quality/crosstalk_report.h"
#include "quality/web_crotches.h"

#include <algorithm>
#include <cstdio>

namespace handrig::quality {
namespace {

/// Per control point: whether `angles` moves it from rest.
std::vector<bool> moved_points(const RigDeformer& deformer, const JointAngles& angles) {
  const ControlPose pose = deformer.control_pose(angles);
  const auto& controls = deformer.deformer().controls();
  std::vector<bool> moved(controls.size());
  for (std::size_t k = 0; k < controls.size(); ++k) moved[k] = glm::distance(pose.positions[k], controls[k].rest) > 1e-9;
  return moved;
}

std::string joint_names(const Skeleton& s, const std::vector<int>& joints) {
  std::string out;
  for (const int j : joints) out += (out.empty() ? "" : "+") + s.joint(j).name;
  return out.empty() ? "-" : out;
}

}  // namespace

std::vector<std::string> crosstalk_report(const RigDeformer& deformer, const BoneLayout& bones, const JointAngles& angles,
                                          int v, const std::vector<glm::dvec3>& rest, int lines) {
  std::vector<std::string> out;
  if (v < 0) return out;
  const Skeleton& s = deformer.rig().skeleton;
  const int j = bones.owner[v];
  const double along = j < 0 ? 0 : std::max(0.0, along_bone(bones, j, rest[v]));
  const char* units = deformer.rig().units.empty() ? "cm" : deformer.rig().units.c_str();
  char line[256];
  std::snprintf(line, sizeof line, "vertex %d of %s at %.2f of its bone, (%.4g, %.4g, %.4g), %.4g %s from the bone", v,
                j < 0 ? "-" : s.joint(j).name.c_str(), along, rest[v].x, rest[v].y, rest[v].z, bones.owner_distance[v], units);
  out.push_back(line);
  const std::vector<bool> moved = moved_points(deformer, angles);
  const Deformer& d = deformer.deformer();
  std::vector<NeighborWeight> reached;
  for (const NeighborWeight& n : d.row(v))
    if (n.id >= d.cage_count() && moved[n.id - d.cage_count()]) reached.push_back(n);
  std::sort(reached.begin(), reached.end(), [](const NeighborWeight& a, const NeighborWeight& b) { return a.u > b.u; });
  std::snprintf(line, sizeof line, "  %zu of its %zu natural neighbours move", reached.size(), d.row(v).size());
  out.push_back(line);
  for (std::size_t i = 0; i < reached.size() && static_cast<int>(i) < lines; ++i) {
    const int k = reached[i].id - d.cage_count();
    const RigPoint& p = deformer.rig().points[k];
    const PointMotion& m = deformer.motions().motions[k];
    std::snprintf(line, sizeof line, "  point %d (%s, %s %s) u %.4f at (%.4g, %.4g, %.4g), %.4g %s away", p.id,
                  p.kind == PointKind::Constraint ? "constraint" : p.kind == PointKind::Inflation ? "inflation" : "standard",
                  m.role == PointMotion::Role::Line ? "line of" : "full", joint_names(s, m.joints).c_str(), reached[i].u,
                  p.position.x, p.position.y, p.position.z, glm::distance(p.position, rest[v]), units);
    out.push_back(line);
  }
  return out;
}

int vertices_reached(const RigDeformer& deformer, const JointAngles& angles, const std::vector<int>& vertices) {
  const std::vector<bool> moved = moved_points(deformer, angles);
  const Deformer& d = deformer.deformer();
  int count = 0;
  for (const int v : vertices) {
    const auto row = d.row(v);
    count += std::any_of(row.begin(), row.end(), [&](const NeighborWeight& n) { return n.id >= d.cage_count() && moved[n.id - d.cage_count()]; });
  }
  return count;
}

}  // namespace handrig::quality
