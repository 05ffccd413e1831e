#include "editor/point_commands.h"

#include <algorithm>
#include <cmath>

#include "dffd/error.h"
#include "dffd/number_limits.h"
#include "editor/joint_segments.h"
#include "editor/rig_edit_command.h"
#include "editor/rig_lookup.h"

namespace handrig::editor {
namespace {

int next_id(const Rig& rig) {
  int id = 0;
  for (const RigPoint& p : rig.points) id = std::max(id, p.id + 1);
  return id;
}

std::string describe(const glm::dvec3& p) {
  return "(" + format_value(p.x) + ", " + format_value(p.y) + ", " + format_value(p.z) + ")";
}

/// Throws when a point other than `id` sits at `p`.
void check_free_position(const Rig& rig, int id, const glm::dvec3& p) {
  for (const RigPoint& q : rig.points)
    if (q.id != id && q.position == p)
      throw InputError("control point " + std::to_string(q.id) + " is already at " + describe(p) + "; two points cannot share a place");
}

/// taken[v]: vertex v is held by a constraint point other than those in `moving`.
std::vector<bool> taken_vertices(const Rig& rig, std::size_t vertex_count, const std::vector<int>& moving) {
  std::vector<bool> taken(vertex_count, false);
  for (const RigPoint& p : rig.points)
    if (p.vertex && !contains(moving, p.id)) taken[*p.vertex] = true;
  return taken;
}

/// Binds `p` to the free vertex nearest to `target` and puts it there.
void bind_nearest(RigPoint& p, const glm::dvec3& target, const Mesh& rest, std::vector<bool>& taken) {
  const std::optional<int> v = nearest_free_vertex(rest, target, taken);
  if (!v) throw InputError("every mesh vertex already holds a constraint point");
  taken[*v] = true;
  p.vertex = *v;
  p.position = rest.positions[*v];
}

std::optional<int> inflation_owner(const Rig& rig, int id) {
  for (std::size_t w = 0; w < rig.wrinkles.size(); ++w)
    if (rig.wrinkles[w].inflation_point == id) return static_cast<int>(w);
  return std::nullopt;
}

std::string join_ids(std::vector<int> ids) {
  std::sort(ids.begin(), ids.end());
  std::string out;
  for (const int id : ids) {
    if (!out.empty()) out += ' ';
    out += std::to_string(id);
  }
  return out;
}

}  // namespace

std::unique_ptr<Command> spawn_point(PointKind kind, SkinPick pick, std::optional<double> offset, SpawnOffsets defaults) {
  return rig_edit(std::string("spawn ") + to_string(kind) + " point", [=](const EditorState& state) {
    const Rig& rig = state.rig();
    RigPoint point = spawned_point(state.mesh(), pick, kind, next_id(rig), offset, defaults);
    if (point.vertex)
      for (const RigPoint& q : rig.points)
        if (q.vertex == point.vertex)
          throw InputError("vertex " + std::to_string(*point.vertex) + " already holds constraint point " + std::to_string(q.id));
    check_free_position(rig, point.id, point.position);
    RigEdit edit{rig, state.selection, {}};
    edit.rig.points.push_back(point);
    edit.selection.points.push_back(point.id);
    edit.note = std::string("spawned ") + to_string(kind) + " point " + std::to_string(point.id);
    const std::optional<int> joint = segment_joint(rig.skeleton, rest_point(state.mesh(), pick));
    // The selected wrinkle is the one being built: the point joins it, not whichever wrinkle the
    // segment's joint has first (a DIP point must not slip into the PIP's wrinkle unnoticed).
    if (state.selection.wrinkle)
      if (const std::optional<int> k = rig.wrinkle_index(*state.selection.wrinkle)) {
        Wrinkle& w = edit.rig.wrinkles[*k];
        w.influenced_points.push_back(point.id);
        edit.note += ", influenced by the selected wrinkle " + w.name;
        if (joint && rig.skeleton.joint(*joint).name != w.joint)
          edit.note += " (the skin there is on the segment of " + rig.skeleton.joint(*joint).name + ")";
        return edit;
      }
    if (!joint) {
      edit.note += ", in no wrinkle (no joint moves that part)";
      return edit;
    }
    const std::string& name = rig.skeleton.joint(*joint).name;
    for (Wrinkle& w : edit.rig.wrinkles)
      if (w.joint == name) {
        w.influenced_points.push_back(point.id);
        edit.note += ", influenced by wrinkle " + w.name + " of the joint whose segment holds it (select a wrinkle to choose)";
        return edit;
      }
    edit.note += ", in no wrinkle (joint " + name + " has none yet)";
    return edit;
  });
}

std::unique_ptr<Command> delete_points(std::vector<int> ids) {
  return rig_edit(ids.size() == 1 ? "delete point" : "delete points", [ids](const EditorState& state) {
    const Rig& rig = state.rig();
    check_point_ids(rig, ids, "delete");
    for (const Wrinkle& w : rig.wrinkles)
      if (w.axis_points)
        for (const int id : {w.axis_points->first, w.axis_points->second})
          if (contains(ids, id))
            throw InputError("control point " + std::to_string(id) + " is an axis point of wrinkle " + w.name +
                             ": give the wrinkle other axis points first");
    if (rig.points.size() - ids.size() < 4)
      throw InputError("DFFD needs at least 4 control points; deleting " + std::to_string(ids.size()) + " would leave " +
                       std::to_string(rig.points.size() - ids.size()));
    RigEdit edit{rig, state.selection, {}};
    std::erase_if(edit.rig.points, [&](const RigPoint& p) { return contains(ids, p.id); });
    for (Wrinkle& w : edit.rig.wrinkles) {
      w.wrinkle_points = without(w.wrinkle_points, ids);
      w.influenced_points = without(w.influenced_points, ids);
      if (w.inflation_point && contains(ids, *w.inflation_point)) {
        w.inflation_point.reset();
        w.inflation_curve.clear();
      }
      if (w.closed && w.wrinkle_points.size() < 3) w.closed = false;
    }
    edit.selection.points = without(edit.selection.points, ids);
    return edit;
  });
}

std::unique_ptr<Command> move_points(std::vector<std::pair<int, glm::dvec3>> targets) {
  std::vector<int> ids;
  for (const auto& [id, p] : targets) ids.push_back(id);
  const std::string key = "move points " + join_ids(ids);
  return rig_edit(ids.size() == 1 ? "move point" : "move points", [targets, ids](const EditorState& state) {
    const Rig& rig = state.rig();
    check_point_ids(rig, ids, "move");
    std::vector<bool> taken = taken_vertices(rig, state.mesh().vertex_count(), ids);
    RigEdit edit{rig, state.selection, {}};
    for (const auto& [id, target] : targets) {
      require_magnitude_xyz(target, "control point " + std::to_string(id) + ": the new position");
      RigPoint& p = edit.rig.points[point_index_of(rig, id)];
      if (p.kind == PointKind::Constraint)
        bind_nearest(p, target, state.mesh(), taken);
      else
        p.position = target;
    }
    for (const int id : ids) check_free_position(edit.rig, id, edit.rig.points[point_index_of(rig, id)].position);
    return edit;
  }, key);
}

std::unique_ptr<Command> set_point_kind(std::vector<int> ids, PointKind kind) {
  return rig_edit(std::string("make ") + to_string(kind) + " point" + (ids.size() == 1 ? "" : "s"), [ids, kind](const EditorState& state) {
    const Rig& rig = state.rig();
    check_point_ids(rig, ids, "changing the kind");
    std::vector<bool> taken = taken_vertices(rig, state.mesh().vertex_count(), {});
    RigEdit edit{rig, state.selection, {}};
    for (const int id : ids) {
      RigPoint& p = edit.rig.points[point_index_of(rig, id)];
      if (p.kind == kind) continue;
      if (const auto w = inflation_owner(rig, id))
        throw InputError("control point " + std::to_string(id) + " is the inflation point of wrinkle " + rig.wrinkles[*w].name +
                         ": give the wrinkle another inflation point (or none) first");
      if (kind == PointKind::Constraint) {
        bind_nearest(p, p.position, state.mesh(), taken);
        check_free_position(edit.rig, id, p.position);
      } else {
        p.vertex.reset();
      }
      p.kind = kind;
    }
    return edit;
  });
}

std::unique_ptr<Command> set_point_weight(std::vector<int> ids, double weight) {
  return rig_edit("set weight", [ids, weight](const EditorState& state) {
    const Rig& rig = state.rig();
    check_point_ids(rig, ids, "setting the weight");
    require_weight(weight, "setting the weight");
    RigEdit edit{rig, state.selection, {}};
    for (const int id : ids) {
      edit.rig.points[point_index_of(rig, id)].weight = weight;
      if (const auto w = inflation_owner(rig, id); w && !rig.wrinkles[*w].inflation_curve.empty())
        edit.note = "control point " + std::to_string(id) + " is the inflation point of wrinkle " + rig.wrinkles[*w].name +
                    ": its curve sets its weight when posed";
    }
    return edit;
  });
}

}  // namespace handrig::editor
