#pragma once
// Seams: a glTF or FBX file splits a vertex wherever its texture coordinates or normals change, so
// one place of the skin is several vertices. Welding finds the copies, so that the DFFD and the
// topology checks see one closed skin and every copy moves exactly as its first one does.
//
// Tolerance: none. Copies are welded only when their positions are equal to the bit. Exporters
// write the copies of a split vertex from one value, so they are equal; welding nearby but distinct
// positions would change the file's geometry and could close a real gap (between lips, fingers
// pressed together) that a tolerance in mesh units cannot tell from a seam.
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace handrig {

struct VertexWeld {
  /// For each of the V vertices of the file, its welded vertex (0 .. U-1), numbered in order of
  /// first appearance.
  std::vector<int> welded;
  /// For each of the U welded vertices, its first copy in the file: first[welded[v]] <= v.
  std::vector<int> first;

  std::size_t copies() const { return welded.size() - first.size(); }
  bool identity() const { return welded.size() == first.size(); }
};

/// The copies among `positions` (exactly equal positions; -0.0 equals 0.0).
VertexWeld weld_equal_positions(std::span<const glm::dvec3> positions);

/// `mesh` with its copies welded: positions of the first copies, triangles renumbered (same count
/// and order), the uvs and normals kept per corner.
Mesh welded_mesh(const Mesh& mesh, const VertexWeld& weld);

/// Makes every copy equal to its first copy (bit for bit): `positions[v] = positions[first[welded[v]]]`.
void close_seams(const VertexWeld& weld, std::span<glm::dvec3> positions);

}  // namespace handrig
