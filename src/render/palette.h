#pragma once
// The renderer's colours, in sRGB (what lands in the image), so tests can check what they see.
#include <array>

#include "render/scene.h"

namespace handrig::render {

/// An sRGB colour, components in [0, 1].
struct Rgb {
  float r = 0, g = 0, b = 0;
};

namespace palette {

inline constexpr Rgb background_top{0.235f, 0.255f, 0.290f};     ///< top edge of the gradient
inline constexpr Rgb background_bottom{0.106f, 0.114f, 0.133f};  ///< bottom edge
inline constexpr Rgb skin{0.886f, 0.663f, 0.553f};               ///< skin albedo (lit, it reads warmer)
inline constexpr Rgb grid_line{0.62f, 0.66f, 0.72f};
inline constexpr Rgb wire{0.20f, 0.12f, 0.10f};

inline constexpr Rgb standard_point{0.22f, 0.52f, 0.95f};    ///< blue
inline constexpr Rgb constraint_point{0.98f, 0.62f, 0.10f};  ///< amber
inline constexpr Rgb inflation_point{0.30f, 0.82f, 0.38f};   ///< green
inline constexpr Rgb marker{0.95f, 0.95f, 0.97f};            ///< near white
inline constexpr Rgb wrinkle_line{0.85f, 0.20f, 0.32f};      ///< crimson
inline constexpr Rgb bone{0.86f, 0.84f, 0.78f};              ///< ivory
inline constexpr Rgb joint{0.18f, 0.72f, 0.78f};             ///< teal
inline constexpr Rgb selected{1.00f, 0.86f, 0.25f};          ///< selection highlight, gold
inline constexpr Rgb flag{0.96f, 0.18f, 0.86f};              ///< warning ring of a flagged sphere, magenta
inline constexpr Rgb cage{0.68f, 0.48f, 0.95f};              ///< DFFD cage corners and edges, violet

inline constexpr Rgb of(SphereKind kind) {
  switch (kind) {
    case SphereKind::standard: return standard_point;
    case SphereKind::constraint: return constraint_point;
    case SphereKind::inflation: return inflation_point;
    case SphereKind::marker: return marker;
  }
  return standard_point;
}

}  // namespace palette
}  // namespace handrig::render
