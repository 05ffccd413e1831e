#pragma once
// The per-frame inner loop of degree-3 DFFD over compressed rows: x' = x + sum_i alpha_i (p'_i - p_i)
// + sum_i (J_i - I) beta_i, which equals sum_i alpha_i p'_i + J_i beta_i (DESIGN.md §2) because the
// coefficients reproduce the identity (sum alpha_i p_i + sum beta_i = x). Written against the
// displacements so that single precision costs an error proportional to how far the nodes moved,
// not to where they are: the rest pose comes out exact whatever the precision.
#include <cstdint>

#include <glm/glm.hpp>

namespace handrig {

/// One row entry with its frame coefficients: node index (32 bits), then s = (beta_x, beta_y,
/// beta_z, alpha), in `Real` (float: 20 bytes an entry; double: 40).
template <class Real>
struct RowCoefficient {
  std::uint32_t node;
  Real s[4];
};

/// A node's motion in one frame, row by row: row[k] = ((J - I)[k][0..2], (p' - p)[k]), so that
/// component k of an entry's term is the dot product of row[k] with its s.
template <class Real>
struct alignas(16) NodeMotion {
  Real row[3][4];
};

template <class Real>
NodeMotion<Real> node_motion(const glm::dvec3& rest, const glm::dvec3& deformed, const glm::dmat3& jacobian) {
  NodeMotion<Real> m{};
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < 3; ++c) m.row[k][c] = Real(jacobian[c][k] - (c == k ? 1.0 : 0.0));  // glm: [column][row]
    m.row[k][3] = Real(deformed[k] - rest[k]);
  }
  return m;
}

/// For each row r in [0, rows) with kind[r] == plain: out[r] = rest[r] + sum over its entries
/// offsets[r] - offsets[0] .. offsets[r + 1] - offsets[0] - 1 of coef of row[k] . s. Other rows
/// are left alone. The float version multiplies and sums in float (4 lanes, one per component of
/// s): with n entries its error per component is at most (n + 4) 2^-24 sum_i sum_j |row_i[k][j]|
/// |s_i[j]|. Compiled for AVX2 + FMA and for baseline x86-64, picked at load time.
void deform_plain_rows(int rows, const std::uint32_t* offsets, const std::uint8_t* kind, std::uint8_t plain,
                       const RowCoefficient<float>* coef, const NodeMotion<float>* motion, const glm::dvec3* rest,
                       glm::dvec3* out);
void deform_plain_rows(int rows, const std::uint32_t* offsets, const std::uint8_t* kind, std::uint8_t plain,
                       const RowCoefficient<double>* coef, const NodeMotion<double>* motion, const glm::dvec3* rest,
                       glm::dvec3* out);

}  // namespace handrig
