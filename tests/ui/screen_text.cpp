#include "screen_text.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "ui/panel_layout.h"

namespace handrig::ui_test {
namespace {

/// 1 where the pixel is ink (bright), 0 elsewhere, row-major.
std::vector<unsigned char> ink_of(const render::Image& image) {
  std::vector<unsigned char> ink(static_cast<std::size_t>(image.width) * image.height);
  for (std::size_t k = 0; k < ink.size(); ++k) {
    const std::uint8_t* p = &image.rgba[k * 4];
    ink[k] = p[0] + p[1] + p[2] > 330 ? 1 : 0;
  }
  return ink;
}

PixelRegion clipped(PixelRegion r, const render::Image& image) {
  return {std::max(r.x0, 0), std::max(r.y0, 0), std::min(r.x1, image.width), std::min(r.y1, image.height)};
}

}  // namespace

PixelRegion status_bar_region(int width, int height) {
  const ui::PanelRect s = ui::layout_panels(static_cast<float>(width), static_cast<float>(height), 0, 1).status;
  return {static_cast<int>(s.x), static_cast<int>(s.y), static_cast<int>(s.x + s.width), static_cast<int>(s.y + s.height)};
}

std::vector<std::string> text_at_right_edge(const render::Image& image, PixelRegion panel, int margin) {
  std::vector<std::string> cut;
  const PixelRegion r = clipped(panel, image);
  for (int y = r.y0 + 20; y < r.y1; ++y)
    for (int x = r.x1 - 1; x >= r.x1 - margin; --x) {
      const auto c = image.at(x, y);
      if (c[0] + c[1] + c[2] > 330 && c[0] > 110) {
        cut.push_back(std::to_string(y) + ":" + std::to_string(x));
        break;
      }
    }
  return cut;
}

ScreenText::ScreenText() : glyphs_(128) {
  ImGuiContext* kept = ImGui::GetCurrentContext();
  ImGuiContext* own = ImGui::CreateContext();
  ImGui::SetCurrentContext(own);
  ImFontConfig config;
  config.SizePixels = 13;
  ImFontAtlas& atlas = *ImGui::GetIO().Fonts;
  ImFont* font = atlas.AddFontDefault(&config);
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  atlas.GetTexDataAsAlpha8(&pixels, &w, &h);
  // The cell reaches down to the lowest descender, which may pass the line's height ('g' and 'q'
  // differ only there).
  line_height_ = static_cast<int>(std::lround(font->FontSize));
  for (int c = 32; c < 127; ++c)
    if (const ImFontGlyph* g = font->FindGlyphNoFallback(static_cast<ImWchar>(c)))
      line_height_ = std::max(line_height_, static_cast<int>(std::ceil(g->Y1)));
  // Each glyph's cell as ImGui draws it at a whole pixel: the atlas (oversampled 3x across, as
  // the editor's font config asks) sampled at each pixel's centre.
  for (int c = 32; c < 127; ++c) {
    const ImFontGlyph* g = font->FindGlyphNoFallback(static_cast<ImWchar>(c));
    if (!g) continue;
    Glyph& out = glyphs_[c];
    out.advance = static_cast<int>(std::lround(g->AdvanceX));
    out.ink.assign(static_cast<std::size_t>(out.advance) * line_height_, 0);
    for (int j = 0; j < line_height_; ++j)
      for (int i = 0; i < out.advance; ++i) {
        const float x = i + 0.5f, y = j + 0.5f;
        if (x < g->X0 || x >= g->X1 || y < g->Y0 || y >= g->Y1) continue;
        const float u = (g->U0 + (x - g->X0) / (g->X1 - g->X0) * (g->U1 - g->U0)) * w;
        const float v = (g->V0 + (y - g->Y0) / (g->Y1 - g->Y0) * (g->V1 - g->V0)) * h;
        out.ink[j * out.advance + i] = pixels[static_cast<int>(v) * w + static_cast<int>(u)] > 127 ? 1 : 0;
      }
  }
  ImGui::DestroyContext(own);
  ImGui::SetCurrentContext(kept);
}

int ScreenText::mismatches(const std::vector<unsigned char>& ink, int width, int height, const std::string& text, int x, int y,
                           int limit) const {
  int wrong = 0;
  for (const char c : text) {
    const Glyph& g = glyph(c);
    for (int j = 0; j < line_height_; ++j)
      for (int i = 0; i < g.advance; ++i) {
        const int px = x + i, py = y + j;
        if (px < 0 || py < 0 || px >= width || py >= height) return limit + 1;
        if (ink[static_cast<std::size_t>(py) * width + px] != g.ink[j * g.advance + i] && ++wrong > limit) return wrong;
      }
    x += g.advance;
  }
  return wrong;
}

std::optional<std::pair<int, int>> ScreenText::find(const render::Image& image, const std::string& text, PixelRegion region) const {
  const std::vector<unsigned char> ink = ink_of(image);
  const PixelRegion r = clipped(region, image);
  int drawn = 0;  // the text's own ink pixels: a match may miss a few of them, no more
  for (const char c : text)
    for (const unsigned char i : glyph(c).ink) drawn += i;
  const int limit = std::max(1, drawn / 50);
  for (int y = r.y0; y + line_height_ <= r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x)
      if (mismatches(ink, image.width, image.height, text, x, y, limit) <= limit) return std::pair{x, y};
  return std::nullopt;
}

bool ScreenText::shown_in_red(const render::Image& image, const std::string& text, PixelRegion region) const {
  const auto at = find(image, text, region);
  if (!at) return false;
  int ink = 0, red = 0;
  for (int j = 0; j < line_height_; ++j)
    for (int i = 0; i < static_cast<int>(text.size()) * glyph(' ').advance; ++i) {
      const auto p = image.at(at->first + i, at->second + j);
      if (p[0] + p[1] + p[2] <= 330) continue;
      ++ink;
      red += p[1] < 180 && p[0] > 200 ? 1 : 0;
    }
  return ink > 0 && red * 10 >= ink * 9;
}

std::string ScreenText::read_line(const render::Image& image, PixelRegion region) const {
  const std::vector<unsigned char> ink = ink_of(image);
  const PixelRegion r = clipped(region, image);
  std::string best;
  std::size_t best_glyphs = 0;
  for (int y = r.y0; y + line_height_ <= r.y1; ++y) {
    std::string line;
    std::size_t glyphs = 0;
    for (int x = r.x0; x + glyph(' ').advance <= r.x1;) {
      char found = 0;
      for (int c = 33; c < 127 && !found; ++c)
        if (glyph(static_cast<char>(c)).advance > 0 && mismatches(ink, image.width, image.height, std::string(1, static_cast<char>(c)), x, y, 0) == 0)
          found = static_cast<char>(c);
      if (found) {
        line += found;
        ++glyphs;
        x += glyph(found).advance;
      } else if (mismatches(ink, image.width, image.height, " ", x, y, 0) == 0) {
        if (!line.empty() && line.back() != ' ') line += ' ';
        x += glyph(' ').advance;
      } else {
        ++x;  // a glyph not on this cell's grid: the next column
      }
    }
    if (glyphs > best_glyphs) best = line, best_glyphs = glyphs;
  }
  while (!best.empty() && best.back() == ' ') best.pop_back();
  return best;
}

}  // namespace handrig::ui_test
