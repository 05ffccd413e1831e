#pragma once
// Which vertices of a mesh moved between two frames: the editor hands the list on with the posed
// skin, so that the renderer's normals, damage and uploads cost the vertices that moved instead of
// the whole mesh. Compared in parallel (TBB, both cores) in blocks, the result in vertex order.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace handrig {

/// The indices v (ascending) where `now[v] != before[v]` (exact comparison; both V entries) into
/// `out`, which is cleared first.
void changed_vertices(std::span<const glm::dvec3> before, std::span<const glm::dvec3> now, std::vector<std::uint32_t>& out);

}  // namespace handrig
