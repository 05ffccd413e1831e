#pragma once
// Framing the skin in the part of the window the panels leave free: the 3D view fills the whole
// window behind the side panels, so a framed skin must fit the narrower free middle.
#include "editor/editor_state.h"
#include "view/camera.h"

namespace handrig::ui {

/// A camera looking from `view` that fits the posed skin into the middle `free_fraction` (0..1]
/// of the viewport's width.
view::Camera framed_view(const editor::EditorState& state, view::NamedView view, double free_fraction);

/// The current camera's orientation kept, aimed at the posed skin's centre from the nearest
/// distance at which its bounding box fits the free middle of the viewport (Home / F).
view::Camera framed_all(const editor::EditorState& state, double free_fraction);

/// The same for the selection (its points, the selected wrinkle's points, the selected joint's
/// posed centre) with a margin of 5% of the skin's size; the whole skin when nothing is selected.
view::Camera framed_selection(const editor::EditorState& state, double free_fraction);
/// The same for any box.
view::Camera framed_box(const editor::EditorState& state, const Box3& box, double free_fraction);

/// World units per pixel at the camera's target, for panning.
double units_per_pixel(const view::Camera& camera, const view::Viewport& viewport);

}  // namespace handrig::ui
