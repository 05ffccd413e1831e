#pragma once
// Whether a place lies strictly inside a Delaunay cell's circumsphere, decided as the Sibson
// queries decide it (a floating-point filter on the stored sphere, TetMesh's CellSphere, and the
// exact predicate within its error bound): the inverse question of SibsonQuery::neighbors (which
// cells hold this place), asked for the skin found near one cell.
#include <glm/glm.hpp>

#include "dffd/tet_mesh.h"

namespace handrig {

/// True when `x` is strictly inside the circumsphere of cell `cell` of `t` (on the sphere: false).
/// Exact: the same answer for a cell of the same four points in any triangulation.
bool inside_circumsphere(const TetMesh& t, int cell, const glm::dvec3& x);

/// The squared radius of a ball about the cell's stored sphere centre that holds every place
/// inside_circumsphere() accepts (the filter's error bound at twice the radius, added).
double circumsphere_query_radius2(const CellSphere& s);

}  // namespace handrig
