#pragma once
// Whether every coordinate of a point is finite (neither NaN nor infinite); core GLM has no such test.
#include <cmath>

#include <glm/glm.hpp>

namespace handrig {

inline bool is_finite(const glm::dvec3& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

}  // namespace handrig
