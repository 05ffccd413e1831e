#pragma once
// The pixels a frame can have changed since the last one: the screen rectangle bounding what moved
// (skin triangles, spheres, tubes) where it was and where it is now. The renderer redraws only that
// rectangle (scissored) when nothing else changed, so a dragged finger costs its own pixels, not
// the window's. No GL.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace handrig::render {

/// Pixels [x0, x1) x [y0, y1), GL's convention: x to the right, y up from the bottom row.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long long area() const { return empty() ? 0 : static_cast<long long>(x1 - x0) * (y1 - y0); }
};

/// Accumulates world-space boxes seen through `projection * view` on a `width` x `height` target.
/// A box reaching behind the near plane (where projection breaks down) makes the whole target damaged.
class DamageRect {
 public:
  DamageRect(const glm::mat4& view_projection, int width, int height);

  /// The axis-aligned cube of half side `radius` (cm, >= 0) around `center` (world cm): it holds a
  /// sphere of that radius, and a tube's end caps of that radius.
  void add_cube(const glm::vec3& center, float radius);
  /// A point (a skin vertex: a triangle lies in its corners' hull).
  void add_point(const glm::vec3& p);
  /// Marks everything damaged.
  void add_all() { all_ = true; }

  bool all() const { return all_; }
  /// The damaged pixels grown by `margin` pixels on every side (anti-aliased edges), clipped to the
  /// target; all of it when all(); empty when nothing was added.
  PixelRect rect(int margin) const;

 private:
  glm::mat4 view_projection_;
  int width_, height_;
  bool all_ = false;
  float lo_x_, lo_y_, hi_x_, hi_y_;  // NDC
};

}  // namespace handrig::render
