#pragma once
// Where a control point spawned from a pick goes, on the rest mesh (DESIGN.md §3, §4):
// - standard and inflation: the picked triangle's barycentre moved out along its normal by an
//   offset, so `triangle` and `offset` (kept as provenance) give its position;
// - constraint: on the picked triangle's corner nearest to the picked point, bound to it.
#include <optional>

#include "editor/skin_pick.h"
#include "mesh/mesh.h"
#include "rig/rig.h"

namespace handrig::editor {

/// Default offsets of spawned points, as fractions of the rest mesh's box diagonal.
struct SpawnOffsets {
  double standard = 0.015;
  double inflation = 0.06;
};

/// The rest point a pick means: the barycentric combination of the triangle's rest corners.
glm::dvec3 rest_point(const Mesh& rest, const SkinPick& pick);

/// The point spawned of `kind` from `pick` on the rest mesh `rest`, with id `id` and weight 1.
/// `offset` (mesh units, standard and inflation points) defaults to the fraction in `defaults` of
/// the mesh's box diagonal. Throws InputError for a triangle out of range or of zero area.
RigPoint spawned_point(const Mesh& rest, const SkinPick& pick, PointKind kind, int id, std::optional<double> offset,
                       const SpawnOffsets& defaults = {});

/// The vertex of `rest` nearest to `p` that `taken` does not hold (taken[v]: vertex v is bound
/// to a constraint point already), or nullopt when every vertex is taken.
std::optional<int> nearest_free_vertex(const Mesh& rest, const glm::dvec3& p, const std::vector<bool>& taken);

}  // namespace handrig::editor
