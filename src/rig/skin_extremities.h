#pragma once
// A hand's digit tips found from its skin alone: the places farthest along the skin from the wrist,
// each farther than all the skin around it (the ends of the fingers and the thumb, wherever they
// point: a spread or tucked thumb, spread fingers).
#include <cstddef>
#include <vector>

#include "mesh/mesh.h"

namespace handrig {

/// The vertices of `mesh` (welded: seam copies merged, so that the skin is one surface) that are
/// local maxima of the distance along the skin's edges from `sources` (the wrist end's vertices),
/// each at least as far as every vertex within `radius` of it along the skin, mesh units; by that
/// distance, farthest first; only the first `count` (a big mesh's skin has thousands of small
/// ones). Empty when `sources` is.
std::vector<int> skin_extremities(const Mesh& mesh, const std::vector<int>& sources, double radius,
                                  std::size_t count = static_cast<std::size_t>(-1));

}  // namespace handrig
