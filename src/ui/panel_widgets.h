#pragma once
// ImGui widgets whose edit becomes one command when it ends: the value being dragged or typed is
// kept in PanelScratch meanwhile, so the state is changed once, not every frame.
#include "ui/panel_scratch.h"

namespace handrig::ui {

/// A drag field over `count` (1..4) floats showing `values`; returns true, with `values` set to
/// the result, on the frame the edit ends.
bool buffered_drag(const char* label, float* values, int count, PanelScratch& scratch, float speed, float min = 0,
                   float max = 0, const char* format = "%.3f");

/// A hint in the disabled text colour, wrapped to the panel's width.
void hint(const char* text);

}  // namespace handrig::ui
