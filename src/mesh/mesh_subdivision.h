#pragma once
// Uniform 1-to-4 refinement of triangle meshes.
#include "mesh/mesh.h"

namespace handrig {

/// Splits every triangle (a, b, c) into four at its edge midpoints m_ab, m_bc, m_ca:
/// (a, m_ab, m_ca), (m_ab, b, m_bc), (m_ca, m_bc, c), (m_ab, m_bc, m_ca), in that order, keeping
/// the orientation. The input's vertices keep their indices; each edge's midpoint follows, in the
/// order the edges are first met going through the triangles. Angles are unchanged (the four
/// children are similar to their parent). Drops uvs and normals. Throws std::invalid_argument
/// when a triangle refers to a missing vertex.
Mesh subdivide_midpoint(const Mesh& mesh);

}  // namespace handrig
