#include "editor/summary.h"

#include "editor/rig_lookup.h"

namespace handrig::editor {
namespace {

std::string or_none(const std::string& text) { return text.empty() ? "none" : text; }

std::string joints_text(const Skeleton& skeleton) {
  std::string out;
  for (const Joint& j : skeleton.joints())
    out += (out.empty() ? "" : ", ") + j.name + (j.parent < 0 ? " (root)" : " (parent " + skeleton.joint(j.parent).name + ")");
  return out;
}

std::string wrinkles_text(const Rig& rig) {
  std::string out;
  for (const Wrinkle& w : rig.wrinkles) {
    out += (out.empty() ? "" : ", ") + w.name + " (" + wrinkle_label(w) + ", " + std::to_string(w.wrinkle_points.size()) +
           (w.closed ? " closed" : "") + " line, " + std::to_string(w.influenced_points.size()) + " influenced";
    if (w.inflation_point) out += ", inflation " + std::to_string(*w.inflation_point);
    out += ")";
  }
  return out;
}

std::string pose_text(const Rig& rig) {
  std::string out;
  if (rig.pose)
    for (const auto& [joint, dofs] : *rig.pose)
      for (const auto& [dof, angle] : dofs) out += (out.empty() ? "" : ", ") + joint + "." + dof + " " + format_value(angle);
  return out.empty() ? "rest" : out;
}

}  // namespace

std::string selection_text(const Selection& selection) {
  std::string points;
  for (const int id : selection.points) {
    points += ' ';
    points += std::to_string(id);
  }
  return "points" + (points.empty() ? std::string(" none") : points) + "; wrinkle " + selection.wrinkle.value_or("none") +
         "; joint " + selection.joint.value_or("none");
}

std::string summary_text(const Editor& editor) {
  const EditorState& state = editor.state();
  const Rig& rig = state.rig();
  std::size_t kinds[3] = {0, 0, 0};
  for (const RigPoint& p : rig.points) ++kinds[static_cast<int>(p.kind)];
  std::string out;
  out += "rig: " + or_none(state.document().path) + (editor.dirty() ? " (unsaved changes)" : "") + "\n";
  const std::string& mesh_file = state.document().mesh_file;
  out += "mesh: " + (mesh_file.empty() ? std::string("in memory (written beside the rig when saved)") : mesh_file) + ", " + std::to_string(state.mesh().vertex_count()) + " vertices, " +
         std::to_string(state.mesh().face_count()) + " triangles\n";
  out += "dffd: degree " + std::to_string(rig.dffd.degree) + ", cage " +
         (rig.dffd.cage.enabled ? "box " + format_value(rig.dffd.cage.scale) : std::string("none")) + "\n";
  out += "control points: " + std::to_string(rig.points.size()) + " (" + std::to_string(kinds[0]) + " standard, " +
         std::to_string(kinds[1]) + " constraint, " + std::to_string(kinds[2]) + " inflation)\n";
  out += "joints: " + joints_text(rig.skeleton) + "\n";
  out += "wrinkles: " + or_none(wrinkles_text(rig)) + "\n";
  out += "pose: " + pose_text(rig) + "\n";
  out += "selection: " + selection_text(state.selection) + "\n";
  out += "history: " + std::to_string(editor.undo_depth()) + " undo, " + std::to_string(editor.redo_depth()) + " redo\n";
  return out;
}

}  // namespace handrig::editor
