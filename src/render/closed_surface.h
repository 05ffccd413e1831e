#pragma once
// Whether a triangle mesh is a closed surface facing outwards, so that its back faces can never be
// seen from outside and the renderer may cull them (on a CPU rasteriser that halves the skin's cost).
#include <array>
#include <span>

#include <glm/glm.hpp>

namespace handrig::render {

/// True when every directed edge (a, b) of a triangle is matched by exactly one (b, a) of another
/// (closed and consistently oriented) and the enclosed signed volume is positive (counter-clockwise
/// seen from outside). False for an empty mesh.
bool is_closed_outward(std::span<const glm::dvec3> positions, std::span<const std::array<int, 3>> triangles);

}  // namespace handrig::render
