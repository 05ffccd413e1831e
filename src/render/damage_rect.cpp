#include "render/damage_rect.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/vec4.hpp>

namespace handrig::render {

DamageRect::DamageRect(const glm::mat4& view_projection, int width, int height)
    : view_projection_(view_projection),
      width_(width),
      height_(height),
      lo_x_(std::numeric_limits<float>::infinity()),
      lo_y_(std::numeric_limits<float>::infinity()),
      hi_x_(-std::numeric_limits<float>::infinity()),
      hi_y_(-std::numeric_limits<float>::infinity()) {}

void DamageRect::add_cube(const glm::vec3& center, float radius) {
  for (int k = 0; k < 8 && !all_; ++k)
    add_point(center + radius * glm::vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
}

void DamageRect::add_point(const glm::vec3& p) {
  if (all_) return;
  const glm::vec4 clip = view_projection_ * glm::vec4(p, 1.0f);
  // In front of the near plane (-w <= z) the projection is a continuous map that keeps segments
  // straight: the hull of the corners' images holds the image of their hull. Otherwise (or with
  // a non-finite point) give up.
  if (!(clip.w > 0 && clip.z >= -clip.w) || !std::isfinite(clip.x) || !std::isfinite(clip.y)) {
    all_ = true;
    return;
  }
  const float x = clip.x / clip.w, y = clip.y / clip.w;
  lo_x_ = std::min(lo_x_, x), hi_x_ = std::max(hi_x_, x);
  lo_y_ = std::min(lo_y_, y), hi_y_ = std::max(hi_y_, y);
}

PixelRect DamageRect::rect(int margin) const {
  if (all_) return {0, 0, width_, height_};
  if (!(lo_x_ <= hi_x_)) return {};
  const auto to_pixels = [](float ndc, int size) { return (ndc * 0.5f + 0.5f) * static_cast<float>(size); };
  const auto clamp_to = [](float v, int size) { return static_cast<int>(std::clamp(v, 0.0f, static_cast<float>(size))); };
  PixelRect r;
  r.x0 = clamp_to(std::floor(to_pixels(lo_x_, width_)) - margin, width_);
  r.x1 = clamp_to(std::ceil(to_pixels(hi_x_, width_)) + margin, width_);
  r.y0 = clamp_to(std::floor(to_pixels(lo_y_, height_)) - margin, height_);
  r.y1 = clamp_to(std::ceil(to_pixels(hi_y_, height_)) + margin, height_);
  return r;
}

}  // namespace handrig::render
