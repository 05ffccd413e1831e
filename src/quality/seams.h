#pragma once
// Seams opened: copies of one rest position (a file's seam, split for its UVs or normals) that a
// deformation no longer keeps equal.
#include <span>

#include "mesh/vertex_weld.h"

namespace handrig::quality {

struct OpenedSeams {
  int copies = 0;     ///< copies whose posed position differs from their first copy's
  double widest = 0;  ///< the largest such difference, mesh units
};

/// The copies of `weld` (of the rest skin) that `posed` (V positions) has pulled apart.
OpenedSeams opened_seams(const VertexWeld& weld, std::span<const glm::dvec3> posed);

}  // namespace handrig::quality
