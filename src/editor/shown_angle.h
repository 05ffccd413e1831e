#pragma once
// Angles typed or dragged in the window are single-precision floats (ImGui's sliders) shown to a
// tenth of a degree; stored as they come they carry the float's noise into the rig file
// (45.79999923706055). shown_angle() rounds to the tenth the slider shows, so the double saved is
// the nearest one to that decimal and the file reads 45.8.
namespace handrig::editor {

/// `degrees` rounded to the nearest 0.1 degree (halves away from zero).
double shown_angle(double degrees);

}  // namespace handrig::editor
