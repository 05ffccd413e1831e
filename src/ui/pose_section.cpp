// The Pose section: every joint's DOF sliders grouped by digit, each digit and the whole hand
// with a reset; the pose library (one click applies a pose, the slider blends towards it); one
// digit's angles copied or mirrored onto another. Each change is one undo step (a slider drag merges).
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "editor/pose_commands.h"
#include "editor/pose_library.h"
#include "editor/shown_angle.h"
#include "rig/pose_file.h"
#include "ui/panel_widgets.h"
#include "ui/panels.h"

namespace handrig::ui {
namespace {

/// The digits in skeleton order, by name prefix ("" collects joints without one, e.g. "wrist").
std::vector<std::string> digits_of(const Skeleton& skeleton) {
  std::vector<std::string> digits;
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const std::string d = editor::digit_prefix(skeleton.joint(static_cast<int>(j)).name);
    if (std::find(digits.begin(), digits.end(), d) == digits.end()) digits.push_back(d);
  }
  return digits;
}

void digit_sliders(const editor::EditorState& state, const std::string& digit, Actions& actions) {
  const Skeleton& skeleton = state.rig().skeleton;
  PoseAngles reset = editor::pose_of(skeleton, state.angles());
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const Joint& joint = skeleton.joint(static_cast<int>(j));
    if (editor::digit_prefix(joint.name) != digit) continue;
    for (std::size_t d = 0; d < joint.dofs.size(); ++d) {
      const Dof& dof = joint.dofs[d];
      reset[joint.name][dof.name] = 0;
      const std::string label = joint.name + "." + dof.name;
      ImGui::TextUnformatted(label.c_str());
      ImGui::SetNextItemWidth(-1.0f);
      float angle = static_cast<float>(state.angles()[j][d]);
      if (ImGui::SliderFloat(("##" + label).c_str(), &angle, static_cast<float>(dof.min), static_cast<float>(dof.max), "%.1f deg"))
        actions.add([name = joint.name, dof = dof.name, angle](Workspace& w) {
          w.drag(editor::set_joint_angle(name, dof, editor::shown_angle(angle)), EditKind::pose);
        });
      if (ImGui::IsItemDeactivated()) actions.add([](Workspace& w) { w.end_drag(); });
    }
  }
  if (ImGui::SmallButton(("reset " + (digit.empty() ? std::string("others") : digit)).c_str()))
    actions.add([reset, digit](Workspace& w) { w.edit(editor::set_pose(reset, "reset " + digit), EditKind::pose); });
}

void library(const editor::EditorState& state, PanelScratch& scratch, Actions& actions) {
  if (scratch.listed_folder != scratch.pose_folder || scratch.library.empty()) {
    scratch.library = editor::library_poses(scratch.pose_folder);
    scratch.listed_folder = scratch.pose_folder;
  }
  if (scratch.library.empty()) return hint("no pose library (assets/poses)");
  hint("Library: a click poses the hand, the slider blends from the current pose");
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::SliderFloat("##blend", &scratch.pose_blend, 0.0f, 1.0f, "blend %.2f");
  // Three buttons a row, fewer when the longest name would not fit its button.
  const ImGuiStyle& style = ImGui::GetStyle();
  float widest = 0;
  for (const editor::LibraryPose& pose : scratch.library) widest = std::max(widest, ImGui::CalcTextSize(pose.name.c_str()).x);
  const float room = ImGui::GetContentRegionAvail().x;
  const int columns = std::clamp(static_cast<int>((room + style.ItemSpacing.x) / (widest + 2 * style.FramePadding.x + style.ItemSpacing.x)), 1, 3);
  const float width = (room - (columns - 1) * style.ItemSpacing.x) / columns;
  int column = 0;
  for (const editor::LibraryPose& pose : scratch.library) {
    if (column++ % columns) ImGui::SameLine();
    if (ImGui::Button(pose.name.c_str(), {width, 0}))
      actions.add([pose, weight = static_cast<double>(scratch.pose_blend)](Workspace& w) {
        const Skeleton& skeleton = w.state().rig().skeleton;
        const PoseAngles target = read_pose(pose.path, skeleton);
        w.edit(editor::set_pose(editor::blended_pose(skeleton, w.state().angles(), target, weight), "pose " + pose.name), EditKind::pose);
      });
  }
  (void)state;
}

void copy_digit(const editor::EditorState& state, std::vector<std::string> digits, PanelScratch& scratch, Actions& actions) {
  digits.erase(std::remove(digits.begin(), digits.end(), std::string()), digits.end());  // joints of no digit
  if (digits.size() < 2) return;
  const int n = static_cast<int>(digits.size());
  scratch.copy_from = std::clamp(scratch.copy_from, 0, n - 1);
  scratch.copy_to = std::clamp(scratch.copy_to, 0, n - 1);
  // Each combo as wide as the longest digit's name and its arrow.
  float widest = 0;
  for (const std::string& d : digits) widest = std::max(widest, ImGui::CalcTextSize(d.c_str()).x);
  const float width = widest + 2 * ImGui::GetStyle().FramePadding.x + ImGui::GetFrameHeight();
  const auto combo = [&](const char* label, int& chosen) {
    ImGui::SetNextItemWidth(width);
    if (ImGui::BeginCombo(label, digits[chosen].c_str())) {
      for (int k = 0; k < n; ++k)
        if (ImGui::Selectable(digits[k].c_str(), k == chosen)) chosen = k;
      ImGui::EndCombo();
    }
  };
  combo("to##copy_from", scratch.copy_from);
  ImGui::SameLine();
  combo("##copy_to", scratch.copy_to);
  ImGui::SameLine();
  // Copy: the same angles joint by joint; Mirror: abduction turned the other way (a mirror image).
  for (const bool mirror : {false, true}) {
    if (mirror) same_line_if_fits("Mirror");
    if (ImGui::Button(mirror ? "Mirror" : "Copy"))
      actions.add([from = digits[scratch.copy_from], to = digits[scratch.copy_to], mirror](Workspace& w) {
        const editor::EditorState& s = w.state();
        PoseAngles pose = mirror ? editor::mirrored_digit_pose(s.rig().skeleton, s.angles(), from, to)
                                 : editor::copied_digit_pose(s.rig().skeleton, s.angles(), from, to);
        w.edit(editor::set_pose(std::move(pose), (mirror ? "mirror " : "copy ") + from + " to " + to), EditKind::pose);
      });
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(mirror ? "the angles joint by joint, abduction mirrored (spread towards the other side)"
                               : "the same angles joint by joint (index_mcp -> middle_mcp, ...)");
  }
  (void)state;
}

/// The range-of-motion check's button and its worst steps; a click on one poses the hand there.
void range_of_motion(const std::vector<editor::MotionStep>& worst, Actions& actions) {
  if (ImGui::Button("Range of motion check")) actions.add([](Workspace& w) { w.check_range_of_motion(); });
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("turns each DOF alone through its limits and lists the poses with the most skin faces turned over");
  for (std::size_t k = 0; k < worst.size(); ++k) {
    const editor::MotionStep& s = worst[k];
    char label[160];
    std::snprintf(label, sizeof label, "%zu. %s.%s %.1f deg: %d faces##rom%zu", k + 1, s.joint.c_str(), s.dof.c_str(), s.angle, s.turned_over, k);
    if (ImGui::Selectable(label))
      actions.add([pose = PoseAngles{{s.joint, {{s.dof, s.angle}}}}, name = s.joint + "." + s.dof](Workspace& w) {
        w.edit(editor::set_pose(pose, "range of motion " + name), EditKind::pose);
      });
  }
}

}  // namespace

void pose_section(const editor::EditorState& state, PanelScratch& scratch, Actions& actions) {
  library(state, scratch, actions);
  const std::vector<std::string> digits = digits_of(state.rig().skeleton);
  copy_digit(state, digits, scratch, actions);
  if (ImGui::Button("Reset all (rest pose)")) actions.add([](Workspace& w) { w.edit(editor::rest_pose(), EditKind::pose); });
  range_of_motion(scratch.worst_motion, actions);
  for (const std::string& digit : digits)
    if (ImGui::TreeNode(digit.empty() ? "other joints" : digit.c_str())) {
      digit_sliders(state, digit, actions);
      ImGui::TreePop();
    }
}

}  // namespace handrig::ui
