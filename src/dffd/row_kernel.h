#pragma once
// The per-frame inner loop of degree-3 DFFD over one block of compressed rows, in one pass:
// x' = x + sum_i alpha_i (p'_i - p_i) + sum_i (J_i - I) beta_i, which equals sum_i alpha_i p'_i +
// J_i beta_i (DESIGN.md §2) because the coefficients reproduce the identity (sum alpha_i p_i +
// sum beta_i = x). Written against the displacements so that single precision costs an error
// proportional to how far the nodes moved, not to where they are: the rest pose comes out exact
// whatever the precision. Rows with one weighted neighbour k (an inflation point) take the same
// form with coefficients that are polynomials in t = w - 1, w its weight:
// x' = (x + t u_k p_k) / D + sum_i (alpha_i(t) (p'_i - p_i) + (J_i - I) beta_i(t)) / D^3,
// D = 1 + t u_k, the first term being where the weights alone put x at rest. D^3 x' is the Bezier
// sum over the unnormalised coordinates (u_i, and w u_k): a term of multi-index K carries
// w^(K_k), and only the ordinates b_kkk, b_kkj touch w^2 and w^3, all of them neighbour k's
// position and Jacobian. So alpha_i, beta_i are linear in t for every i != k, cubic for k.
#include <cstdint>

#include <glm/glm.hpp>

#include "dffd/sibson.h"

namespace handrig {

/// One row entry with its frame coefficients: node index (32 bits), then s = (beta_x, beta_y,
/// beta_z, alpha), in `Real` (float: 20 bytes an entry; double: 40).
template <class Real>
struct RowCoefficient {
  std::uint32_t node;
  Real s[4];
};

/// An entry of a row with one weighted neighbour: s[m] = the t^m coefficient of D^3 (beta, alpha),
/// m = 0, 1 (float: 36 bytes an entry; double: 72).
template <class Real>
struct WeightedCoefficient {
  std::uint32_t node;
  Real s[2][4];
};

/// A row's one weighted neighbour: its node, its place in the row, its Sibson coordinate u, and
/// the t^2 and t^3 coefficients of its (beta, alpha) (in double: one per row).
struct WeightedRow {
  std::uint32_t node;
  std::uint32_t entry;
  double u;
  double s[2][4];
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

/// How a frozen row is evaluated.
enum class RowKind : std::uint8_t {
  Fixed,        ///< outside the hull: stays at rest
  Single,       ///< one neighbour (on a node, or a constraint vertex): follows it
  Plain,        ///< no weighted neighbour: RowCoefficient entries
  OneWeighted,  ///< one weighted neighbour: WeightedCoefficient entries and a WeightedRow
  Generic,      ///< several weighted neighbours: evaluated from the coordinates (not here)
};

/// One block's rows as the kernel reads them. Row r's entries are offsets[r] - offsets[0] ..
/// offsets[r + 1] - offsets[0] - 1 of `entries`; the Plain rows' coefficients follow one another
/// in `plain`, the OneWeighted rows' in `weighted` (with one `weighted_rows` each).
template <class Real>
struct BlockRows {
  int rows = 0;
  const std::uint32_t* offsets = nullptr;
  const RowKind* kind = nullptr;
  const NeighborWeight* entries = nullptr;
  const RowCoefficient<Real>* plain = nullptr;
  const WeightedCoefficient<Real>* weighted = nullptr;
  const WeightedRow* weighted_rows = nullptr;
};

/// One frame as the kernel reads it, by node: motions, deformed and rest positions, weights.
template <class Real>
struct FrameNodes {
  const NodeMotion<Real>* motion = nullptr;
  const glm::dvec3* positions = nullptr;
  const glm::dvec3* rest = nullptr;
  const double* weights = nullptr;
};

/// out[r] for every row r of `b` but the Generic ones (left alone), `rest` the block's rest vertices.
/// The float version multiplies and sums in float (4 lanes, one per component of s): for a Plain
/// row of n entries its error per component is at most (n + 4) 2^-24 sum_i sum_j |row_i[k][j]|
/// |s_i[j]|. Compiled for AVX2 + FMA and for baseline x86-64, picked at the first call by what the CPU supports.
void deform_block(const BlockRows<float>& b, const FrameNodes<float>& f, const glm::dvec3* rest, glm::dvec3* out);
void deform_block(const BlockRows<double>& b, const FrameNodes<double>& f, const glm::dvec3* rest, glm::dvec3* out);

}  // namespace handrig
