#pragma once
// Broken vertices: a posed skin's positions that are NaN or infinite.
#include <span>

#include <glm/glm.hpp>

namespace handrig::quality {

/// How many of `posed` have a coordinate that is NaN or infinite.
int non_finite_vertices(std::span<const glm::dvec3> posed);

}  // namespace handrig::quality
