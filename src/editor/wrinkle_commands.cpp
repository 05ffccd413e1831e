#include "editor/wrinkle_commands.h"

#include <algorithm>
#include <cmath>

#include "dffd/error.h"
#include "dffd/number_limits.h"
#include "editor/rig_edit_command.h"
#include "editor/rig_lookup.h"

namespace handrig::editor {
namespace {

const InflationCurve kDefaultCurve{{0, 1}, {90, 3}};

const char* role_name(WrinkleRole role) { return role == WrinkleRole::line ? "line" : "influenced set"; }

glm::dvec3 position_of(const Rig& rig, int id) { return rig.points[point_index_of(rig, id)].position; }

bool is_axis_point(const Wrinkle& w, int id) { return w.axis_points && (w.axis_points->first == id || w.axis_points->second == id); }

/// Takes `ids` out of the influenced sets of the wrinkles at joint `joint` or below it.
void release_from_influenced(Rig& rig, int joint, const std::vector<int>& ids) {
  for (Wrinkle& w : rig.wrinkles)
    if (rig.skeleton.is_ancestor(joint, *rig.skeleton.find(w.joint))) w.influenced_points = without(w.influenced_points, ids);
}

void open_if_short(Wrinkle& w) {
  if (w.closed && w.wrinkle_points.size() < 3) w.closed = false;
}

/// The pair (a, b) of `line` whose b - a runs furthest along `axis`; the furthest apart pair when
/// every direction is square to it.
std::pair<int, int> axis_pair(const Rig& rig, const std::vector<int>& line, const glm::dvec3& axis) {
  std::pair<int, int> along{line[0], line[1]}, apart = along;
  double best_along = -INFINITY, best_apart = -INFINITY;
  for (const int a : line)
    for (const int b : line) {
      if (a == b) continue;
      const glm::dvec3 d = position_of(rig, b) - position_of(rig, a);
      if (glm::dot(d, axis) > best_along) best_along = glm::dot(d, axis), along = {a, b};
      if (glm::length(d) > best_apart) best_apart = glm::length(d), apart = {a, b};
    }
  return best_along > 1e-9 * best_apart ? along : apart;
}

/// Runs `change` on a copy of the rig's wrinkle `name` and returns the edit.
template <class Change>
RigEdit edit_wrinkle(const EditorState& state, const std::string& name, Change change) {
  RigEdit edit{state.rig(), state.selection, {}};
  change(edit.rig, edit.rig.wrinkles[wrinkle_index_of(state.rig(), name)]);
  return edit;
}

}  // namespace

std::unique_ptr<Command> create_wrinkle(std::string name, std::string joint, std::optional<std::string> dof, std::vector<int> line) {
  return rig_edit("create wrinkle", [=](const EditorState& state) {
    const Rig& rig = state.rig();
    if (name.empty()) throw InputError("a wrinkle needs a name");
    if (rig.wrinkle_index(name)) throw InputError("a wrinkle is already called \"" + name + "\"");
    const int j = joint_index_of(rig.skeleton, joint);
    int d = 0;
    if (dof) {
      const std::optional<int> found = rig.skeleton.find_dof(j, *dof);
      if (!found) throw InputError("joint " + joint + " has no DOF \"" + *dof + "\"");
      d = *found;
    }
    if (line.size() < 2) throw InputError("select at least 2 control points for the wrinkle's line, got " + std::to_string(line.size()));
    check_point_ids(rig, line, "creating a wrinkle");
    Wrinkle w;
    w.name = name;
    w.joint = joint;
    w.dof = dof;
    w.wrinkle_points = line;
    w.axis_points = axis_pair(rig, line, rig.skeleton.joint(j).dofs[d].axis);
    RigEdit edit{rig, state.selection, {}};
    release_from_influenced(edit.rig, j, line);
    edit.rig.wrinkles.push_back(w);
    edit.selection.wrinkle = name;
    edit.note = "wrinkle " + name + " at " + wrinkle_label(w) + ": " + std::to_string(line.size()) + " line points, axis " +
                std::to_string(w.axis_points->first) + " -> " + std::to_string(w.axis_points->second);
    return edit;
  });
}

std::unique_ptr<Command> add_to_wrinkle(std::string wrinkle, WrinkleRole role, std::vector<int> ids) {
  return rig_edit(std::string("add to wrinkle ") + role_name(role), [=](const EditorState& state) {
    check_point_ids(state.rig(), ids, "adding to a wrinkle");
    return edit_wrinkle(state, wrinkle, [&](Rig& rig, Wrinkle& w) {
      if (role == WrinkleRole::line) {
        release_from_influenced(rig, *rig.skeleton.find(w.joint), ids);
        for (const int id : ids)
          if (!contains(w.wrinkle_points, id)) w.wrinkle_points.push_back(id);
        return;
      }
      for (const int id : ids)
        if (is_axis_point(w, id))
          throw InputError("control point " + std::to_string(id) + " is an axis point of wrinkle " + w.name + ": it stays on its line");
      w.wrinkle_points = without(w.wrinkle_points, ids);
      open_if_short(w);
      for (const int id : ids)
        if (!contains(w.influenced_points, id)) w.influenced_points.push_back(id);
    });
  });
}

std::unique_ptr<Command> remove_from_wrinkle(std::string wrinkle, WrinkleRole role, std::vector<int> ids) {
  return rig_edit(std::string("remove from wrinkle ") + role_name(role), [=](const EditorState& state) {
    check_point_ids(state.rig(), ids, "removing from a wrinkle");
    return edit_wrinkle(state, wrinkle, [&](Rig&, Wrinkle& w) {
      std::vector<int>& list = role == WrinkleRole::line ? w.wrinkle_points : w.influenced_points;
      bool any = false;
      for (const int id : ids) {
        any = any || contains(list, id);
        if (role == WrinkleRole::line && is_axis_point(w, id))
          throw InputError("control point " + std::to_string(id) + " is an axis point of wrinkle " + w.name +
                           ": give the wrinkle other axis points first");
      }
      if (!any) throw InputError(std::string("none of the selected points is in the ") + role_name(role) + " of wrinkle " + w.name);
      list = without(list, ids);
      open_if_short(w);
    });
  });
}

std::unique_ptr<Command> set_axis_points(std::string wrinkle, int first, int second) {
  return rig_edit("set wrinkle axis", [=](const EditorState& state) {
    return edit_wrinkle(state, wrinkle, [&](Rig& rig, Wrinkle& w) {
      for (const int id : {first, second}) {
        point_index_of(rig, id);
        if (!contains(w.wrinkle_points, id))
          throw InputError("axis point " + std::to_string(id) + " is not on the line of wrinkle " + w.name);
      }
      if (first == second || position_of(rig, first) == position_of(rig, second))
        throw InputError("the axis points must be two points at different places");
      w.axis_points = std::pair{first, second};
      w.axis_from.reset();
    });
  });
}

std::unique_ptr<Command> set_axis_from(std::string wrinkle, std::string source) {
  return rig_edit("take wrinkle axis", [=](const EditorState& state) {
    return edit_wrinkle(state, wrinkle, [&](Rig& rig, Wrinkle& w) {
      wrinkle_index_of(rig, source);
      for (std::string at = source;;) {
        if (at == w.name) throw InputError("wrinkle " + w.name + " cannot take its axis from " + source + ": the axis_from links would form a cycle");
        const Wrinkle& next = rig.wrinkles[wrinkle_index_of(rig, at)];
        if (!next.axis_from) break;
        at = *next.axis_from;
      }
      w.axis_from = source;
      w.axis_points.reset();
    });
  });
}

std::unique_ptr<Command> set_inflation_point(std::string wrinkle, std::optional<int> id) {
  return rig_edit("set inflation point", [=](const EditorState& state) {
    RigEdit edit = edit_wrinkle(state, wrinkle, [&](Rig& rig, Wrinkle& w) {
      if (!id) {
        w.inflation_point.reset();
        w.inflation_curve.clear();
        return;
      }
      const RigPoint& p = rig.points[point_index_of(rig, *id)];
      if (p.kind != PointKind::Inflation)
        throw InputError("control point " + std::to_string(*id) + " is a " + to_string(p.kind) + " point, not an inflation point");
      for (const Wrinkle& other : rig.wrinkles)
        if (other.name != w.name && other.inflation_point == id)
          throw InputError("control point " + std::to_string(*id) + " is already the inflation point of wrinkle " + other.name);
      w.inflation_point = id;
      if (w.inflation_curve.empty()) w.inflation_curve = kDefaultCurve;
    });
    return edit;
  });
}

std::unique_ptr<Command> set_inflation_curve(std::string wrinkle, InflationCurve curve) {
  return rig_edit("edit inflation curve", [=](const EditorState& state) {
    return edit_wrinkle(state, wrinkle, [&](Rig&, Wrinkle& w) {
      if (!w.inflation_point) throw InputError("wrinkle " + w.name + " has no inflation point: set one first");
      if (curve.empty()) throw InputError("an inflation curve needs at least one [angle, weight] knot");
      for (std::size_t k = 0; k < curve.size(); ++k) {
        const auto [angle, weight] = curve[k];
        require_magnitude(angle, "the curve's angle " + std::to_string(k));
        if (!(weight > 0)) throw InputError("an inflation weight must be greater than 0, got " + format_value(weight));
        require_weight(weight, "the curve's weight " + std::to_string(k));
        if (k > 0 && !(angle > curve[k - 1].first))
          throw InputError("the curve's angles must increase: " + format_value(angle) + " follows " + format_value(curve[k - 1].first));
      }
      w.inflation_curve = curve;
    });
  });
}

std::unique_ptr<Command> set_wrinkle_closed(std::string wrinkle, bool closed) {
  return rig_edit(closed ? "close wrinkle line" : "open wrinkle line", [=](const EditorState& state) {
    return edit_wrinkle(state, wrinkle, [&](Rig&, Wrinkle& w) {
      if (closed && w.wrinkle_points.size() < 3)
        throw InputError("a closed wrinkle line needs at least 3 points; wrinkle " + w.name + " has " + std::to_string(w.wrinkle_points.size()));
      w.closed = closed;
    });
  });
}

std::unique_ptr<Command> move_in_wrinkle_line(std::string wrinkle, int id, int position) {
  return rig_edit("reorder wrinkle line", [=](const EditorState& state) {
    return edit_wrinkle(state, wrinkle, [&](Rig&, Wrinkle& w) {
      std::vector<int>& line = w.wrinkle_points;
      const auto at = std::find(line.begin(), line.end(), id);
      if (at == line.end()) throw InputError("point " + std::to_string(id) + " is not on the line of wrinkle " + w.name);
      if (position < 0 || position >= static_cast<int>(line.size()))
        throw InputError("wrinkle " + w.name + "'s line has places 0 to " + std::to_string(line.size() - 1) + ", not " + std::to_string(position));
      line.erase(at);
      line.insert(line.begin() + position, id);
    });
  });
}

std::unique_ptr<Command> delete_wrinkle(std::string wrinkle) {
  return rig_edit("delete wrinkle", [=](const EditorState& state) {
    const Rig& rig = state.rig();
    const int index = wrinkle_index_of(rig, wrinkle);
    for (const Wrinkle& w : rig.wrinkles)
      if (w.axis_from == wrinkle)
        throw InputError("wrinkle " + w.name + " takes its axis from " + wrinkle + ": give it an axis of its own first");
    RigEdit edit{rig, state.selection, {}};
    edit.rig.wrinkles.erase(edit.rig.wrinkles.begin() + index);
    if (edit.selection.wrinkle == wrinkle) edit.selection.wrinkle.reset();
    return edit;
  });
}

}  // namespace handrig::editor
