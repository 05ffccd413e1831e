#include "ui/panel_layout.h"

#include <algorithm>

namespace handrig::ui {

PanelLayout layout_panels(float width, float height, float menu_height, float scale) {
  const float side = std::min(270 * scale, width * 0.26f);
  const float status = 24 * scale;
  const float top = menu_height, bottom = std::max(top, height - status);
  const float column = bottom - top;
  const float tools = std::min(176 * scale, column * 0.3f);  // three rows of buttons and the Wrinkle tool's steps
  const float properties = column - std::min(192 * scale, column * 0.4f);
  PanelLayout layout;
  layout.tools = {0, top, side, tools};
  layout.outliner = {0, top + tools, side, column - tools};
  layout.properties = {width - side, top, side, properties};
  layout.display = {width - side, top + properties, side, column - properties};
  layout.status = {0, bottom, width, height - bottom};
  layout.free_fraction = width > 0 ? std::max(0.1, (width - 2.0 * side) / width) : 1.0;
  return layout;
}

}  // namespace handrig::ui
