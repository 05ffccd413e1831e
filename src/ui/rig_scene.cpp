#include "ui/rig_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/skin_uvs.h"

namespace handrig::ui {
namespace {

render::SphereKind sphere_kind(PointKind kind) {
  switch (kind) {
    case PointKind::Standard: return render::SphereKind::standard;
    case PointKind::Constraint: return render::SphereKind::constraint;
    case PointKind::Inflation: return render::SphereKind::inflation;
  }
  return render::SphereKind::standard;
}

bool contains(std::span<const int> ids, int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

/// Position in `wrinkle_points` of control point `id`, or -1.
int line_position(const Wrinkle& w, int id) {
  const auto it = std::find(w.wrinkle_points.begin(), w.wrinkle_points.end(), id);
  return it == w.wrinkle_points.end() ? -1 : static_cast<int>(it - w.wrinkle_points.begin());
}

void check_sizes(const Rig& rig, const Mesh& mesh, const RigFrameView& frame) {
  const auto mismatch = [](const char* what, std::size_t got, std::size_t want) {
    throw std::invalid_argument(std::string("build_rig_scene: ") + what + " has " + std::to_string(got) +
                                " entries, expected " + std::to_string(want));
  };
  if (frame.skin.size() != mesh.positions.size()) mismatch("the skin", frame.skin.size(), mesh.positions.size());
  if (frame.point_positions.size() != rig.points.size())
    mismatch("the control points", frame.point_positions.size(), rig.points.size());
  if (!frame.point_weights.empty() && frame.point_weights.size() != rig.points.size())
    mismatch("the weights", frame.point_weights.size(), rig.points.size());
  if (frame.joint_centres.size() != rig.skeleton.size())
    mismatch("the joint centres", frame.joint_centres.size(), rig.skeleton.size());
  if (!frame.heat.empty() && frame.heat.size() != mesh.positions.size())
    mismatch("the heat values", frame.heat.size(), mesh.positions.size());
  if (!frame.cage.empty() && frame.cage.size() != 8) mismatch("the cage", frame.cage.size(), 8);
}

void fill_skin(const Mesh& mesh, const RigFrameView& frame, bool heat, render::Skin& skin) {
  const bool new_topology = frame.topology_version == 0 || skin.topology_version != frame.topology_version;
  if (new_topology) {
    skin.triangles = mesh.triangles;
    skin.uvs = render::vertex_uvs(mesh);
  }
  const bool same_positions = !new_topology && frame.positions_version != 0 &&
                              skin.positions_version == frame.positions_version &&
                              skin.positions.size() == frame.skin.size() && skin.heat.empty() != heat;
  const bool hinted = !new_topology && !same_positions && frame.changed_since != 0 && frame.positions_version != 0 &&
                      skin.positions_version == frame.changed_since && skin.positions.size() == frame.skin.size() &&
                      skin.heat.empty() != heat;
  skin.topology_version = frame.topology_version;
  skin.positions_version = frame.positions_version;
  if (same_positions) return;  // an idle frame: nothing to copy
  if (hinted) {  // a drag: the vertices that moved, the heat as it was
    for (const std::uint32_t v : frame.changed) skin.positions[v] = frame.skin[v];
    skin.changed_since = frame.changed_since;
    skin.changed.assign(frame.changed.begin(), frame.changed.end());
    return;
  }
  skin.changed_since = 0;
  skin.changed.clear();
  skin.positions.assign(frame.skin.begin(), frame.skin.end());
  if (heat) skin.heat.assign(frame.heat.begin(), frame.heat.end());
  else skin.heat.clear();
}

/// Every control point (`controls`), or only those in no wrinkle, flagged (`unassigned`), or both.
void fill_controls(const Rig& rig, const RigFrameView& frame, const RigSelection& selection, const RigLayers& layers,
                   const OverlaySizes& sizes, std::vector<render::Sphere>& spheres) {
  std::vector<bool> unassigned;
  if (layers.unassigned) points_in_no_wrinkle(rig, unassigned);
  const Wrinkle* only = nullptr;
  if (layers.only_selected_wrinkle && selection.wrinkle)
    for (const Wrinkle& w : rig.wrinkles)
      if (w.name == *selection.wrinkle) only = &w;
  for (std::size_t k = 0; k < rig.points.size(); ++k) {
    const bool flagged = layers.unassigned && unassigned[k];
    if (!layers.controls && !flagged) continue;
    const RigPoint& p = rig.points[k];
    if (only && !contains(only->wrinkle_points, p.id) && !contains(only->influenced_points, p.id) && only->inflation_point != p.id)
      continue;
    double radius = sizes.point_radius;
    if (p.kind == PointKind::Inflation) {
      const double weight = frame.point_weights.empty() ? p.weight : frame.point_weights[k];
      radius *= std::cbrt(std::max(weight, 0.0));
    }
    spheres.push_back({frame.point_positions[k], radius, sphere_kind(p.kind), contains(selection.points, p.id), flagged});
  }
}

/// One polyline per wrinkle that has a line (metacarpal wrinkles have none), reusing the
/// polylines' point vectors.
void fill_wrinkles(const Rig& rig, const RigFrameView& frame, const RigSelection& selection, const OverlaySizes& sizes,
                   std::vector<render::Polyline>& lines) {
  std::size_t used = 0;
  for (const Wrinkle& w : rig.wrinkles) {
    if (w.wrinkle_points.empty()) continue;
    if (lines.size() <= used) lines.emplace_back();
    render::Polyline& line = lines[used++];
    line.points.clear();
    line.marked.clear();
    for (const int id : w.wrinkle_points)
      if (const auto k = rig.point_index(id)) line.points.push_back(frame.point_positions[*k]);
    line.closed = w.closed;
    line.radius = sizes.line_radius;
    line.marker_radius = sizes.marker_radius;
    if (w.axis_points)
      for (const int id : {w.axis_points->first, w.axis_points->second})
        if (const int at = line_position(w, id); at >= 0) line.marked.push_back(at);
    line.selected = selection.wrinkle == w.name;
  }
  lines.resize(used);
}

void fill_skeleton(const Rig& rig, const RigFrameView& frame, const RigSelection& selection, const OverlaySizes& sizes,
                   render::Skeleton& skeleton) {
  skeleton.joints.assign(frame.joint_centres.begin(), frame.joint_centres.end());
  skeleton.parents.clear();
  for (const Joint& j : rig.skeleton.joints()) skeleton.parents.push_back(j.parent);
  skeleton.joint_radius = sizes.joint_radius;
  const auto selected = selection.joint ? rig.skeleton.find(*selection.joint) : std::nullopt;
  skeleton.selected = selected ? *selected : -1;
}

/// The box's 8 corners and its 12 edges, each joining two corners whose indices differ in one bit.
void fill_cage(const RigFrameView& frame, const OverlaySizes& sizes, render::Cage& cage) {
  cage.corners.assign(frame.cage.begin(), frame.cage.end());
  cage.radius = sizes.cage_radius;
  for (int bit : {1, 2, 4})
    for (int i = 0; i < static_cast<int>(cage.corners.size()); ++i)
      if (!(i & bit)) cage.edges.push_back({i, i | bit});
}

}  // namespace

std::span<const glm::dvec3> cage_of(const Deformer& deformer) {
  return deformer.nodes().first(static_cast<std::size_t>(deformer.cage_count()));
}

void points_in_no_wrinkle(const Rig& rig, std::vector<bool>& out) {
  std::vector<int> used;
  for (const Wrinkle& w : rig.wrinkles) {
    used.insert(used.end(), w.wrinkle_points.begin(), w.wrinkle_points.end());
    used.insert(used.end(), w.influenced_points.begin(), w.influenced_points.end());
    if (w.inflation_point) used.push_back(*w.inflation_point);
  }
  std::sort(used.begin(), used.end());
  out.resize(rig.points.size());
  for (std::size_t k = 0; k < rig.points.size(); ++k)
    out[k] = !std::binary_search(used.begin(), used.end(), rig.points[k].id);
}

OverlaySizes OverlaySizes::for_diagonal(double diagonal) {
  return {.point_radius = 0.0095 * diagonal,
          .line_radius = 0.003 * diagonal,
          .marker_radius = 0.013 * diagonal,
          .joint_radius = 0.014 * diagonal,
          .cage_radius = 0.0025 * diagonal};
}

void build_rig_scene(const Rig& rig, const Mesh& rest_mesh, const RigFrameView& frame, const RigSelection& selection,
                     const RigLayers& layers, const OverlaySizes& sizes, render::Scene& scene) {
  check_sizes(rig, rest_mesh, frame);
  const bool heat = (layers.heat_point.has_value() || layers.heat_values) && !frame.heat.empty();
  fill_skin(rest_mesh, frame, heat, scene.skin);

  scene.spheres.clear();
  if (layers.controls || layers.unassigned) fill_controls(rig, frame, selection, layers, sizes, scene.spheres);
  if (layers.wrinkles) fill_wrinkles(rig, frame, selection, sizes, scene.polylines);
  else scene.polylines.clear();
  scene.skeleton.joints.clear();
  scene.skeleton.parents.clear();
  scene.skeleton.selected = -1;
  if (layers.skeleton) fill_skeleton(rig, frame, selection, sizes, scene.skeleton);
  scene.cage.corners.clear();
  scene.cage.edges.clear();
  if (layers.cage) fill_cage(frame, sizes, scene.cage);

  render::Display& d = scene.display;
  d.skin = layers.skin;
  d.wireframe = layers.wireframe;
  d.heat = heat;
  d.xray = layers.xray;
  d.texture = layers.texture;
  d.overlays = layers.controls || layers.wrinkles || layers.skeleton || layers.cage || layers.unassigned;
}

void posed_joint_centres(const Skeleton& skeleton, std::span<const Rigid> world, std::vector<glm::dvec3>& out) {
  if (world.size() != skeleton.size())
    throw std::invalid_argument("posed_joint_centres: " + std::to_string(world.size()) + " transforms for " +
                                std::to_string(skeleton.size()) + " joints");
  out.resize(skeleton.size());
  for (std::size_t j = 0; j < skeleton.size(); ++j) out[j] = world[j](skeleton.joint(static_cast<int>(j)).center);
}

}  // namespace handrig::ui
