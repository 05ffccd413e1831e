#pragma once
// Text the editor drew with Dear ImGui's default font, read back from a window's pixels. The
// editor loads ProggyClean at 13 px (ImGuiSession at content scale 1, as under Xvfb), a pixel font
// drawn at whole pixels, so each glyph's cell sampled from the font atlas matches the pixels.
// A pixel is ink when it is bright (R + G + B > 330): ImGui's white text and the status line's red
// warnings are, the dark panels, title bars and status bar behind them are not. ASCII only.
#include <optional>
#include <string>
#include <vector>

#include "render/image.h"

namespace handrig::ui_test {

/// A rectangle of window pixels, columns [x0, x1), rows [y0, y1).
struct PixelRegion {
  int x0, y0, x1, y1;
};

/// The pixel rows of `panel` (below its 20-pixel title) whose text reaches its last `margin`
/// columns, where ImGui's clipping cuts text wider than the panel (text that fits ends before the
/// window padding, 8 px), each as "y:x" of the rightmost text pixel. Text is ink with red above
/// 110: white, the disabled grey, the warnings' orange and red; not the blue of a hovered or
/// clicked header, which spans the panel.
std::vector<std::string> text_at_right_edge(const render::Image& image, PixelRegion panel, int margin = 8);

/// The status bar of a `width` x `height` editor window (its panel layout at scale 1).
PixelRegion status_bar_region(int width, int height);

class ScreenText {
 public:
  /// Builds ImGui's default font atlas at 13 px in a context of its own (the current context,
  /// if any, is kept current).
  ScreenText();

  /// The top left of the line where `text` is drawn inside `region` of `image`, or nullopt.
  std::optional<std::pair<int, int>> find(const render::Image& image, const std::string& text, PixelRegion region) const;
  /// Whether `text` is drawn inside `region` of `image` in red (the status line's warnings):
  /// found, and its ink pixels have green below 180.
  bool shown_in_red(const render::Image& image, const std::string& text, PixelRegion region) const;
  /// The one line of text in `region` (a bar one line high: the status bar), read glyph by glyph
  /// from the row where most glyphs match; runs of blank cells read as one space. For messages.
  std::string read_line(const render::Image& image, PixelRegion region) const;

 private:
  struct Glyph {
    int advance = 0;                 ///< the cell's width
    std::vector<unsigned char> ink;  ///< advance x line height, 1 where the glyph is drawn
  };
  const Glyph& glyph(char c) const { return glyphs_[static_cast<unsigned char>(c) & 127]; }
  /// Pixels of the cells of `text` at pen (x, y) that disagree with the glyphs; stops past `limit`.
  int mismatches(const std::vector<unsigned char>& ink, int width, int height, const std::string& text, int x, int y,
                 int limit) const;

  std::vector<Glyph> glyphs_;
  int line_height_ = 13;  ///< a glyph cell's height: the font's, or its lowest descender's
};

}  // namespace handrig::ui_test
