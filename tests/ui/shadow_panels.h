#pragma once
// The editor's panels headless, for window tests that click widgets: the same panel functions as
// EditorWindow::frame, laid out the same way, in a Dear ImGui context of the window's size and
// style with no drawing. A test moves this context's mouse over a panel until ImGui reports the
// wanted widget as hovered, then clicks there in the real window; each click goes to both, so the
// headless panels follow the window (headers opened, combos chosen). With `run_actions` the clicks'
// actions also run on this process's own Workspace, so panels that depend on the selection follow.
#include <imgui.h>

#include <optional>
#include <string>

#include "ui/panel_layout.h"
#include "ui/panel_scratch.h"
#include "ui/workspace.h"

namespace handrig::ui_test {

class ShadowPanels {
 public:
  /// Opens `rig` in its own Workspace and a `width` x `height` ImGui context styled as
  /// ImGuiSession styles it at content scale 1 (Xvfb).
  ShadowPanels(const std::string& rig, int width, int height, bool run_actions = false);
  ~ShadowPanels();
  ShadowPanels(const ShadowPanels&) = delete;
  ShadowPanels& operator=(const ShadowPanels&) = delete;

  /// One frame with the mouse at `at` (window pixels), its left button `down`; returns the ID of
  /// the item hovered.
  ImGuiID frame(ImVec2 at, bool down);
  /// A click at `at` (press, release), as the window gets it.
  void click(ImVec2 at);
  /// The centre of the item `id` (ImGui's label or "##id") in the ImGui window named `window`
  /// ("Properties", "Outliner", "##Combo_00", ...), searched over that window's rectangle; nullopt
  /// when the window or the item is not there.
  std::optional<ImVec2> find(const char* window, const char* id);
  ui::Workspace& workspace() { return workspace_; }
  const ui::PanelLayout& layout() const { return layout_; }

 private:
  ui::Workspace workspace_;
  ui::PanelScratch scratch_;
  ui::PanelLayout layout_{};
  bool run_actions_;
};

}  // namespace handrig::ui_test
