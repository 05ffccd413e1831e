#pragma once
// An axis-aligned box on glm::dvec3, in mesh units; empty until a point is added.
#include <cmath>

#include <glm/glm.hpp>

namespace handrig {

struct Box3 {
  glm::dvec3 lo{INFINITY, INFINITY, INFINITY};
  glm::dvec3 hi{-INFINITY, -INFINITY, -INFINITY};

  /// Grows the box to contain `p` (a NaN coordinate is ignored, as std::fmin/fmax do).
  void extend(const glm::dvec3& p) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::fmin(lo[i], p[i]);
      hi[i] = std::fmax(hi[i], p[i]);
    }
  }
  bool empty() const { return !(lo.x <= hi.x); }
  glm::dvec3 center() const { return (lo + hi) * 0.5; }
  /// Length of the diagonal; 0 when empty.
  double diagonal() const { return empty() ? 0.0 : glm::length(hi - lo); }
  friend bool operator==(const Box3& a, const Box3& b) { return a.lo == b.lo && a.hi == b.hi; }
};

}  // namespace handrig
