#include "ui/panel_layout.h"

#include <algorithm>

namespace handrig::ui {

namespace {

/// `value` (when > 0, else `fallback`) kept within [lo, hi] (hi wins when they cross).
float within(float value, float fallback, float lo, float hi) { return std::max(std::min(value > 0 ? value : fallback, hi), std::min(lo, hi)); }

}  // namespace

PanelLayout layout_panels(float width, float height, float menu_height, float scale, const PanelSizes& sizes) {
  const float side = within(sizes.side, std::min(270 * scale, width * 0.26f), 120 * scale, width * 0.4f);
  const float status = 24 * scale;
  const float top = menu_height, bottom = std::max(top, height - status);
  const float column = bottom - top;
  // Three rows of buttons and the Wrinkle tool's steps by default.
  const float tools = within(sizes.tools, std::min(176 * scale, column * 0.3f), 60 * scale, column - 80 * scale);
  const float properties = column - within(sizes.display, std::min(192 * scale, column * 0.4f), 60 * scale, column - 80 * scale);
  PanelLayout layout;
  layout.tools = {0, top, side, tools};
  layout.outliner = {0, top + tools, side, column - tools};
  layout.properties = {width - side, top, side, properties};
  layout.display = {width - side, top + properties, side, column - properties};
  layout.status = {0, bottom, width, height - bottom};
  layout.free_fraction = width > 0 ? std::max(0.1, (width - 2.0 * side) / width) : 1.0;
  return layout;
}

PanelSizes resized(PanelSizes sizes, PanelRole role, const PanelRect& rect, float width, float height, float column) {
  if (width != rect.width) sizes.side = width;
  if (height != rect.height) switch (role) {
      case PanelRole::tools: sizes.tools = height; break;
      case PanelRole::outliner: sizes.tools = column - height; break;
      case PanelRole::properties: sizes.display = column - height; break;
      case PanelRole::display: sizes.display = height; break;
    }
  return sizes;
}

}  // namespace handrig::ui
