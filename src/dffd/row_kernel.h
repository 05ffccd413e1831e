#pragma once
// The per-frame inner loop of degree-3 DFFD over compressed rows: x' = x + sum_i alpha_i (p'_i - p_i)
// + sum_i (J_i - I) beta_i, which equals sum_i alpha_i p'_i + J_i beta_i (DESIGN.md §2) because the
// coefficients reproduce the identity (sum alpha_i p_i + sum beta_i = x). Written against the
// displacements so that single-precision coefficients cost an error proportional to how far the
// nodes moved, not to where they are: the rest pose comes out exact whatever the precision.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

namespace handrig {

/// One row entry with its frame coefficients: node index (32 bits), beta (3) and alpha, in `Real`
/// (float: 20 bytes an entry; double: 40).
template <class Real>
struct RowCoefficient {
  std::uint32_t node;
  Real beta[3];
  Real alpha;
};

/// A node's motion in one frame, as the kernel reads it: columns of J - I, then p' - p, each padded
/// to 4 doubles (one 32-byte vector per column).
struct alignas(32) NodeMotion {
  double column[4][4];
};

NodeMotion node_motion(const glm::dvec3& rest, const glm::dvec3& deformed, const glm::dmat3& jacobian);

/// For each row r in [0, rows) with kind[r] == plain: out[r] = rest[r] + sum over the entries
/// offsets[r] .. offsets[r + 1] - 1 of coef (entries indexed from 0 at offsets[0]). Other rows are
/// left alone. Compiled for AVX2 + FMA and for the baseline x86-64, chosen at load time.
void deform_plain_rows(int rows, const std::uint32_t* offsets, const std::uint8_t* kind, std::uint8_t plain,
                       const RowCoefficient<float>* coef, const NodeMotion* motion, const glm::dvec3* rest,
                       glm::dvec3* out);
void deform_plain_rows(int rows, const std::uint32_t* offsets, const std::uint8_t* kind, std::uint8_t plain,
                       const RowCoefficient<double>* coef, const NodeMotion* motion, const glm::dvec3* rest,
                       glm::dvec3* out);

}  // namespace handrig
