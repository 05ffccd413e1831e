#include "ui/viewport_controller.h"

#include <cmath>
#include <cstdio>
#include <exception>

#include "editor/joint_commands.h"
#include "editor/point_commands.h"
#include "editor/point_digits.h"
#include "editor/pose_commands.h"
#include "editor/rig_lookup.h"
#include "editor/view_drag.h"
#include "editor/wrinkle_commands.h"
#include "ui/editor_scene.h"
#include "ui/framing.h"
#include "view/point_picking.h"

namespace handrig::ui {
namespace {

constexpr double kDragThresholdPx = 4;
constexpr double kOrbitDegPerPx = 0.4;
constexpr double kPoseDegPerPx = 0.5;
constexpr double kJointPickRadiusPx = 14;

double distance(view::Pixel a, view::Pixel b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool is_spawn(editor::Tool tool) {
  return tool == editor::Tool::spawn_standard || tool == editor::Tool::spawn_constraint || tool == editor::Tool::spawn_inflation;
}

/// Place: Shift makes a constraint point, Ctrl an inflation point, else the tool's own kind.
PointKind spawn_kind(editor::Tool tool, Modifiers modifiers) {
  if (modifiers.shift) return PointKind::Constraint;
  if (modifiers.ctrl) return PointKind::Inflation;
  if (tool == editor::Tool::spawn_constraint) return PointKind::Constraint;
  if (tool == editor::Tool::spawn_inflation) return PointKind::Inflation;
  return PointKind::Standard;
}

/// "N points selected", naming the digits when the selection spans more than one.
std::string selection_note(const editor::EditorState& state) {
  const std::vector<int>& ids = state.selection.points;
  std::string note = std::to_string(ids.size()) + " points selected";
  const std::vector<std::string> digits = editor::digits_of_points(state.rig(), ids);
  if (digits.size() > 1) {
    note += ", on " + std::to_string(digits.size()) + " digits:";
    for (const std::string& d : digits) note += " " + d;
  }
  return note;
}

/// The camera after the user moved it: no named view any more.
std::string view_note(const view::Camera& camera) {
  char text[96];
  std::snprintf(text, sizeof text, "view: yaw %.0f, pitch %.0f degrees, %.1f from the target", camera.yaw_deg, camera.pitch_deg,
                camera.distance);
  return text;
}

}  // namespace

void ViewportController::handle(const InputFrame& frame, bool panels_have_mouse, Workspace& workspace) {
  for (const InputEvent& event : frame.events) {
    // A click or drag that cannot do what it meant says why in the status line: nothing to answer.
    try {
      handle_event(event, panels_have_mouse, workspace);
    } catch (const std::exception& e) {
      cancel(workspace);
      workspace.warn(e.what());
    }
  }
}

void ViewportController::handle_event(const InputEvent& event, bool panels_have_mouse, Workspace& workspace) {
  {
    switch (event.type) {
      case InputEvent::Type::press:
        if (!panels_have_mouse) press(event, workspace);
        break;
      case InputEvent::Type::move: move(event, workspace); break;
      case InputEvent::Type::release: release(event, workspace); break;
      case InputEvent::Type::scroll:
        if (!panels_have_mouse) zoom_at(event.position, std::pow(0.88, event.scroll), workspace);
        break;
      case InputEvent::Type::key: break;
    }
  }
}

void ViewportController::zoom_at(view::Pixel pixel, double factor, Workspace& workspace) {
  const editor::EditorState& state = workspace.state();
  view::Camera camera = state.view.camera;
  // The point under the cursor stays there: the skin where the cursor is on it, else the point of
  // the cursor's ray at the target's depth. Target and eye move towards it by the same fraction.
  const view::Ray ray = view::pixel_ray(camera, state.view.viewport, pixel);
  glm::dvec3 anchor = ray.at(glm::dot(camera.target - ray.origin, camera.forward()) / glm::dot(ray.direction, camera.forward()));
  if (const auto pick = workspace.editor().pick_skin(pixel)) {
    const auto& tri = state.mesh().triangles[pick->triangle];
    anchor = glm::dvec3{};
    for (int k = 0; k < 3; ++k) anchor = anchor + state.skin()[tri[k]] * pick->barycentric[k];
  }
  const glm::dvec3 eye = camera.eye();
  const glm::dvec3 new_eye = anchor + (eye - anchor) * factor;
  camera.target = anchor + (camera.target - anchor) * factor;
  camera.distance = glm::length(new_eye - camera.target);
  workspace.editor().set_camera(camera);
}

void ViewportController::cancel(Workspace& workspace) {
  if (gesture_ == Gesture::move_points || gesture_ == Gesture::pose_joint || gesture_ == Gesture::move_joint ||
      gesture_ == Gesture::turn_ring)
    workspace.end_drag();
  gesture_ = Gesture::none;
}

std::optional<int> ViewportController::joint_at(const Workspace& workspace, view::Pixel pixel) const {
  const editor::EditorState& state = workspace.state();
  std::vector<glm::dvec3> centres;
  shown_joint_centres(state, false, centres);
  const auto hit = view::pick_nearest_point(state.view.camera, state.view.viewport, centres, pixel, kJointPickRadiusPx);
  if (!hit) return std::nullopt;
  return hit->index;
}

void ViewportController::press(const InputEvent& event, Workspace& workspace) {
  if (gesture_ != Gesture::none) return;
  button_ = event.button;
  start_ = last_ = event.position;
  start_modifiers_ = event.modifiers;
  const Modifiers m = event.modifiers;
  if (event.button == MouseButton::middle || (event.button == MouseButton::left && m.alt)) {
    gesture_ = m.shift ? Gesture::pan : Gesture::orbit;
  } else if (event.button == MouseButton::right && m.alt) {
    gesture_ = Gesture::dolly;
  } else if (event.button == MouseButton::left) {
    if (workspace.display.show_rest) {
      workspace.note("the tools work on the posed skin: turn off Display > Rest first");
      return;
    }
    gesture_ = Gesture::click;
    start_tool_drag(workspace);
  }
}

void ViewportController::start_tool_drag(Workspace& workspace) {
  editor::Editor& editor = workspace.editor();
  const editor::EditorState& state = workspace.state();
  switch (state.tool) {
    case editor::Tool::move_points: {
      if (const auto id = editor.point_at(start_, workspace.display.xray); id && !editor::contains(state.selection.points, *id)) {
        if (start_modifiers_.shift) editor.add_to_selection({*id});
        else editor.select_points({*id});
      }
      if (state.selection.points.empty()) {
        workspace.note("Move: click a control point, or select some first");
        gesture_ = Gesture::none;
        return;
      }
      ids_ = state.selection.points;
      base_.clear(), per_dx_.clear(), per_dy_.clear();
      const auto at = [&](double dx, double dy) { return editor::dragged_points(state, ids_, dx, dy); };
      const auto zero = at(0, 0), right = at(1, 0), down = at(0, 1);
      for (std::size_t k = 0; k < ids_.size(); ++k) {
        base_.push_back(zero[k].second);
        per_dx_.push_back(right[k].second - zero[k].second);
        per_dy_.push_back(down[k].second - zero[k].second);
      }
      gesture_ = Gesture::move_points;
      return;
    }
    case editor::Tool::pose_joint:
    case editor::Tool::move_joint: {
      if (state.tool == editor::Tool::pose_joint && start_ring_drag(workspace)) return;
      const std::optional<int> j = joint_at(workspace, start_);
      if (!j) {
        workspace.note("no joint under the cursor: click on a joint (Display > Skeleton shows them)");
        gesture_ = Gesture::none;
        return;
      }
      const Joint& joint = state.rig().skeleton.joint(*j);
      joint_ = joint.name;
      editor.select_joint(joint_);
      if (state.tool == editor::Tool::pose_joint) {
        dof_ = start_modifiers_.shift && joint.dofs.size() > 1 ? 1 : 0;
        start_angle_ = state.angles()[*j][dof_];
        workspace.note("posing " + joint_ + "." + joint.dofs[dof_].name + ": drag up or down");
        gesture_ = Gesture::pose_joint;
      } else {
        base_ = {joint.center};
        per_dx_ = {editor::dragged_joint_center(state, *j, 1, 0) - joint.center};
        per_dy_ = {editor::dragged_joint_center(state, *j, 0, 1) - joint.center};
        gesture_ = Gesture::move_joint;
      }
      return;
    }
    default: return;  // select and place act on release
  }
}

bool ViewportController::start_ring_drag(Workspace& workspace) {
  const editor::EditorState& state = workspace.state();
  if (!state.selection.joint) return false;
  const std::optional<int> j = state.rig().skeleton.find(*state.selection.joint);
  if (!j) return false;
  const std::vector<editor::GizmoRing> rings = editor::joint_rings(state, *j);
  const auto hit = editor::ring_at(rings, state.view.camera, state.view.viewport, start_);
  if (!hit) return false;
  ring_drag_.emplace(rings[*hit], state.view.camera, state.view.viewport, start_);
  const Joint& joint = state.rig().skeleton.joint(*j);
  joint_ = joint.name;
  dof_ = rings[*hit].dof;
  workspace.note("turning " + joint_ + "." + joint.dofs[dof_].name + ": drag around the ring");
  gesture_ = Gesture::turn_ring;
  return true;
}

void ViewportController::move(const InputEvent& event, Workspace& workspace) {
  const double dx = event.position.x - last_.x, dy = event.position.y - last_.y;
  last_ = event.position;
  editor::Editor& editor = workspace.editor();
  switch (gesture_) {
    case Gesture::orbit: editor.orbit(-dx * kOrbitDegPerPx, dy * kOrbitDegPerPx); break;
    case Gesture::pan: {
      view::Camera camera = workspace.state().view.camera;
      const double unit = units_per_pixel(camera, workspace.state().view.viewport);
      camera.pan(-dx * unit, dy * unit);
      editor.set_camera(camera);
      break;
    }
    case Gesture::dolly: {
      view::Camera camera = workspace.state().view.camera;
      camera.dolly(std::exp(dy * 0.01));
      editor.set_camera(camera);
      break;
    }
    case Gesture::click:
      if (distance(event.position, start_) > kDragThresholdPx) {
        if (workspace.state().tool == editor::Tool::select || workspace.state().tool == editor::Tool::wrinkle) {
          box_base_ = start_modifiers_.shift ? workspace.state().selection.points : std::vector<int>{};
          gesture_ = Gesture::box;
        } else {
          gesture_ = Gesture::none;  // a drag with the Place tool places nothing
        }
      }
      break;
    case Gesture::move_points:
    case Gesture::pose_joint:
    case Gesture::turn_ring:
    case Gesture::move_joint: drag_tool(event.position, workspace); break;
    case Gesture::box:
    case Gesture::none: break;
  }
}

void ViewportController::drag_tool(view::Pixel at, Workspace& workspace) {
  const double dx = at.x - start_.x, dy = at.y - start_.y;
  try {
    if (gesture_ == Gesture::pose_joint || gesture_ == Gesture::turn_ring) {
      const editor::EditorState& state = workspace.state();
      const int j = editor::joint_index_of(state.rig().skeleton, joint_);
      const std::string& dof = state.rig().skeleton.joint(j).dofs[dof_].name;
      const double angle = gesture_ == Gesture::turn_ring ? ring_drag_->angle_at(at) : start_angle_ - dy * kPoseDegPerPx;
      workspace.drag(editor::set_joint_angle(joint_, dof, angle), EditKind::pose);
    } else if (gesture_ == Gesture::move_joint) {
      workspace.drag(editor::move_joint_center(joint_, base_[0] + per_dx_[0] * dx + per_dy_[0] * dy), EditKind::rest);
    } else {
      std::vector<std::pair<int, glm::dvec3>> targets;
      for (std::size_t k = 0; k < ids_.size(); ++k) targets.emplace_back(ids_[k], base_[k] + per_dx_[k] * dx + per_dy_[k] * dy);
      workspace.drag(editor::move_points(std::move(targets)), EditKind::rest);
    }
  } catch (...) {
    cancel(workspace);
    throw;
  }
}

void ViewportController::release(const InputEvent& event, Workspace& workspace) {
  if (gesture_ == Gesture::none || event.button != button_) return;
  const Gesture gesture = gesture_;
  gesture_ = Gesture::none;
  editor::Editor& editor = workspace.editor();
  switch (gesture) {
    case Gesture::click: click(event, workspace); break;
    case Gesture::box: {
      if (workspace.state().tool == editor::Tool::wrinkle && workspace.state().selection.wrinkle) {
        wrinkle_box(event.position, workspace);
        break;
      }
      editor.select_points(box_base_);
      editor.add_to_selection(editor.points_in_box(start_, event.position, workspace.display.xray));
      workspace.note(selection_note(workspace.state()));
      break;
    }
    case Gesture::move_points:
    case Gesture::pose_joint:
    case Gesture::turn_ring:
    case Gesture::move_joint: workspace.end_drag(); break;
    case Gesture::orbit:
    case Gesture::pan:
    case Gesture::dolly: workspace.note(view_note(workspace.state().view.camera)); break;
    default: break;
  }
}

void ViewportController::click(const InputEvent& event, Workspace& workspace) {
  editor::Editor& editor = workspace.editor();
  const editor::Tool tool = workspace.state().tool;
  if (tool == editor::Tool::select) {
    if (const auto id = editor.point_at(event.position, workspace.display.xray)) {
      if (start_modifiers_.shift) editor.add_to_selection({*id});
      else editor.select_points({*id});
      workspace.note("control point " + std::to_string(*id));
    } else if (const auto j = joint_at(workspace, event.position)) {
      editor.select_joint(workspace.state().rig().skeleton.joint(*j).name);
      workspace.note("joint " + *workspace.state().selection.joint);
    } else if (!start_modifiers_.shift) {
      editor.clear_selection();
    }
  } else if (tool == editor::Tool::wrinkle) {
    wrinkle_click(event, workspace);
  } else if (is_spawn(tool)) {
    const std::optional<editor::SkinPick> pick = editor.pick_skin(event.position);
    if (!pick) {
      workspace.note("nothing under the cursor: click on the skin to place a point");
      return;
    }
    workspace.edit(editor::spawn_point(spawn_kind(tool, start_modifiers_), *pick, std::nullopt, editor.options().spawn),
                   EditKind::rest);
  }
}

void ViewportController::wrinkle_click(const InputEvent& event, Workspace& workspace) {
  editor::Editor& editor = workspace.editor();
  const editor::EditorState& state = workspace.state();
  const std::optional<int> id = editor.point_at(event.position, workspace.display.xray);
  if (start_modifiers_.ctrl) {
    const Wrinkle* w = id ? editor::wrinkle_of_point(state.rig(), *id) : nullptr;
    if (!w) return workspace.note(id ? "point " + std::to_string(*id) + " is in no wrinkle" : "Ctrl+click a point of a wrinkle to edit that wrinkle");
    editor.select_wrinkle(w->name);
    axis_first_.reset();
    return workspace.note("wrinkle " + w->name + ": clicks edit its " + to_string(workspace.state().wrinkle_step));
  }
  if (!state.selection.wrinkle) {  // the points of a new wrinkle, in click order
    if (!id) return workspace.note("Wrinkle: click points for a new wrinkle's line, or Ctrl+click a wrinkle's point");
    if (editor::contains(state.selection.points, *id)) editor.select_points(editor::without(state.selection.points, {*id}));
    else editor.add_to_selection({*id});
    return workspace.note(std::to_string(state.selection.points.size()) + " points selected for a new wrinkle (Properties > Wrinkle)");
  }
  if (!id) return workspace.note("nothing under the cursor: click a control point");
  const std::string name = *state.selection.wrinkle;
  const Wrinkle& w = state.rig().wrinkles[editor::wrinkle_index_of(state.rig(), name)];
  using editor::WrinkleRole;
  switch (workspace.state().wrinkle_step) {
    case editor::WrinkleStep::line:
    case editor::WrinkleStep::influenced: {
      const bool line = workspace.state().wrinkle_step == editor::WrinkleStep::line;
      const WrinkleRole role = line ? WrinkleRole::line : WrinkleRole::influenced;
      const bool member = editor::contains(line ? w.wrinkle_points : w.influenced_points, *id);
      workspace.edit(member ? editor::remove_from_wrinkle(name, role, {*id}) : editor::add_to_wrinkle(name, role, {*id}), EditKind::rest);
      return;
    }
    case editor::WrinkleStep::axis:
      if (!axis_first_) {
        axis_first_ = *id;
        return workspace.note("axis of " + name + ": point " + std::to_string(*id) + "; now click the second");
      } else {
        const int first = *axis_first_;
        axis_first_.reset();
        workspace.edit(editor::set_axis_points(name, first, *id), EditKind::rest);
        return;
      }
    case editor::WrinkleStep::inflation: workspace.edit(editor::set_inflation_point(name, *id), EditKind::rest); return;
  }
}

void ViewportController::wrinkle_box(view::Pixel corner, Workspace& workspace) {
  editor::Editor& editor = workspace.editor();
  const editor::EditorState& state = workspace.state();
  const std::string name = *state.selection.wrinkle;
  if (workspace.state().wrinkle_step != editor::WrinkleStep::line && workspace.state().wrinkle_step != editor::WrinkleStep::influenced)
    return workspace.note("a box adds to the line or the influenced set: pick one of those steps");
  std::vector<int> boxed = editor.points_in_box(start_, corner, workspace.display.xray);
  const bool line = workspace.state().wrinkle_step == editor::WrinkleStep::line;
  const Wrinkle& w = state.rig().wrinkles[editor::wrinkle_index_of(state.rig(), name)];
  // Not what the wrinkle holds already, and in the influenced step not its own line either: a box
  // sweeping over the line must not take the line apart (a click on one of its points still moves it).
  boxed = editor::without(boxed, line ? w.wrinkle_points : w.influenced_points);
  if (!line) boxed = editor::without(boxed, w.wrinkle_points);
  // Only the wrinkle's own digit, unless Ctrl was held (Alt+drag orbits): a box over a gap must
  // not pull another finger's points in.
  const std::vector<int> own = editor::points_of_digit(state.rig(), boxed, editor::joint_digit(state.rig().skeleton,
      editor::joint_index_of(state.rig().skeleton, w.joint)));
  const std::size_t others = boxed.size() - own.size();
  if (!start_modifiers_.ctrl) boxed = own;
  if (boxed.empty()) return workspace.note(others ? "the box holds only other digits' points (Ctrl+drag takes them)" : "no new points in the box");
  workspace.edit(editor::add_to_wrinkle(name, line ? editor::WrinkleRole::line : editor::WrinkleRole::influenced, boxed), EditKind::rest);
  if (others)
    workspace.note(start_modifiers_.ctrl ? "added " + std::to_string(boxed.size()) + " points, " + std::to_string(others) + " of them on other digits than " + w.joint
                                         : "added " + std::to_string(boxed.size()) + " points; left out " + std::to_string(others) +
                                               " on other digits (Ctrl+drag takes them)");
}

}  // namespace handrig::ui
