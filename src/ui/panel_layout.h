#pragma once
// Where the panels sit: a layout over the 3D view, recomputed each frame from the window's size
// and the sizes the user dragged the panels' edges to — tools and outliner on the left,
// properties and display on the right, the status bar at the bottom, equal side columns so that
// the free middle is centred (framing.h).
namespace handrig::ui {

struct PanelRect {
  float x = 0, y = 0, width = 0, height = 0;
};

struct PanelLayout {
  PanelRect tools, outliner, properties, display, status;
  double free_fraction = 1;  ///< the share of the width between the side columns
};

/// What the user resized (ImGui units; 0: the default): the side columns' width, the Tools
/// panel's height (the Outliner takes the rest of the left column), the Display panel's height
/// (Properties take the rest of the right one). Kept per user (user_settings.h).
struct PanelSizes {
  float side = 0, tools = 0, display = 0;
  friend bool operator==(const PanelSizes&, const PanelSizes&) = default;
};

/// The layout for a `width` x `height` display (ImGui units) under a menu bar `menu_height` high,
/// with sizes scaled by `scale` (the font scale), `sizes` where given, each clamped so that
/// every panel and the 3D view keep some room.
PanelLayout layout_panels(float width, float height, float menu_height, float scale, const PanelSizes& sizes = {});

/// Which edge of which panel the user may drag, and what it sets.
enum class PanelRole { tools, outliner, properties, display };
/// `sizes` after the panel `role`, laid out at `rect`, was resized to `width` x `height` by its
/// inner edges; `column` is the side column's height.
PanelSizes resized(PanelSizes sizes, PanelRole role, const PanelRect& rect, float width, float height, float column);

}  // namespace handrig::ui
