#pragma once
// Where the panels sit: a fixed layout over the 3D view, recomputed each frame from the window's
// size — tools and outliner on the left, properties and display on the right, the status bar at
// the bottom, equal side columns so that the free middle is centred (framing.h).
namespace handrig::ui {

struct PanelRect {
  float x = 0, y = 0, width = 0, height = 0;
};

struct PanelLayout {
  PanelRect tools, outliner, properties, display, status;
  double free_fraction = 1;  ///< the share of the width between the side columns
};

/// The layout for a `width` x `height` display (ImGui units) under a menu bar `menu_height` high,
/// with sizes scaled by `scale` (the font scale).
PanelLayout layout_panels(float width, float height, float menu_height, float scale);

}  // namespace handrig::ui
