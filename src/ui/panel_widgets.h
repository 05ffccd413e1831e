#pragma once
// ImGui widgets whose edit becomes one command when it ends: the value being dragged or typed is
// kept in PanelScratch meanwhile, so the state is changed once, not every frame.
#include "ui/actions.h"
#include "ui/panel_layout.h"
#include "ui/panel_scratch.h"

namespace handrig::ui {

/// A drag field over `count` (1..4) floats showing `values`; returns true, with `values` set to
/// the result, on the frame the edit ends.
bool buffered_drag(const char* label, float* values, int count, PanelScratch& scratch, float speed, float min = 0,
                   float max = 0, const char* format = "%.3f");

/// Begins (ImGui::Begin) the side panel `name` at `rect`, fixed in place but resizable by its
/// edges; a resize queues the new Workspace::panel_sizes (end it with ImGui::End).
void begin_side_panel(const char* name, const PanelRect& rect, PanelRole role, Actions& actions);

/// ImGui::SameLine() when a button labelled `label` still fits on the current line, so that a
/// row of buttons wraps instead of running past the panel's edge.
void same_line_if_fits(const char* label);

/// A hint in the disabled text colour, wrapped to the panel's width.
void hint(const char* text);

}  // namespace handrig::ui
