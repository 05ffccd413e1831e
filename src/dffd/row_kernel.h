#pragma once
// The per-frame inner loop of degree-3 DFFD over one block of compressed rows, in one pass. The
// rows keep only their natural neighbours (node, coordinate u in float) and, per row, two sums:
// q = sum_i u_i^2 and c = sum_i u_i^2 (p_i - x), x the vertex at rest. Farin's cubic (DESIGN.md §2)
// is x' = sum_i alpha_i p'_i + J_i beta_i with (bezier.cpp, since sum u_i = 1)
//   alpha_i = u_i g_i,  beta_i = u_i / 2 (g_i (x - p_i) - c),  g_i = 1 + u_i - q,
// so the kernel forms each entry's coefficients from u_i and the node's rest position as it goes
// (8 bytes an entry read from memory, instead of 20-36 for stored coefficients), and sums
// x' = x + sum_i alpha_i (p'_i - p_i) + (J_i - I) beta_i, which is the same because the
// coefficients reproduce the identity (sum alpha_i p_i + beta_i = x). Written against the
// displacements so that single precision costs an error proportional to how far the nodes moved,
// not to where they are: the rest pose comes out exact whatever the precision; positions enter
// only as differences x - p_i, formed from coordinates relative to the mesh's centre.
//
// A row with one weighted neighbour k (an inflation point, weight w, t = w - 1) has coordinates
// v_i = u_i / D (v_k = w u_k / D), D = 1 + t u_k, and with r = p_k - x, s = w^2 - 1:
//   X = x + (t u_k / D) r,  Q = (q + s u_k^2) / D^2,  C = (c + r (s u_k^2 - (q + s u_k^2) t u_k / D)) / D^2,
// the same sums for v about X; the kernel computes them once a row (in double) and then runs the
// plain loop with v, Q, C and X in place of u, q, c and x.
#include <cstdint>

#include <glm/glm.hpp>

namespace handrig {

/// A node in one frame as the kernel reads it: row[k] = ((J - I)[k][0..2], (p' - p)[k]), so that
/// component k of an entry's term is the dot product of row[k] with (beta, alpha); `rest` is the
/// node's rest position relative to the frame's origin, rest[3] = 0. One cache line a node.
struct alignas(64) NodeFrame {
  float row[3][4];
  float rest[4];
};

/// `rest` and `deformed` and `jacobian` of one node; `origin` what its rest is measured from.
NodeFrame node_frame(const glm::dvec3& rest, const glm::dvec3& deformed, const glm::dmat3& jacobian,
                     const glm::dvec3& origin);

/// A frozen row's sums: c = sum_i u_i^2 (p_i - x), q = sum_i u_i^2 (u_i as stored, in float).
struct RowShape {
  float c[3];
  float q;
};

/// How a frozen row is evaluated.
enum class RowKind : std::uint8_t {
  Fixed,        ///< outside the hull: stays at rest
  Single,       ///< one neighbour (on a node, or a constraint vertex): follows it
  Plain,        ///< no weighted neighbour: a RowShape
  OneWeighted,  ///< one weighted neighbour: a RowShape and the neighbour's place in the row
  Generic,      ///< several weighted neighbours: evaluated from the coordinates (not here)
};

/// One block's rows as the kernel reads them. Row r's entries are offsets[r] - offsets[0] ..
/// offsets[r + 1] - offsets[0] - 1 of `nodes` and `u`; the Plain and OneWeighted rows' shapes
/// follow one another in `shapes`, and the OneWeighted rows' weighted entries in `weighted_at`.
struct BlockRows {
  int rows = 0;
  const std::uint32_t* offsets = nullptr;
  const RowKind* kind = nullptr;
  const std::uint32_t* nodes = nullptr;
  const float* u = nullptr;
  const RowShape* shapes = nullptr;
  const std::uint32_t* weighted_at = nullptr;
};

/// One frame as the kernel reads it, by node: frames, deformed and rest positions, weights; and
/// the origin NodeFrame::rest is relative to.
struct FrameNodes {
  const NodeFrame* node = nullptr;
  const glm::dvec3* positions = nullptr;
  const glm::dvec3* rest = nullptr;
  const double* weights = nullptr;
  glm::dvec3 origin{};
};

/// out[r] for every row r of `b` but the Generic ones (left alone), `rest` the block's rest
/// vertices. Sums in float, 8 lanes (two entries of four components): the error against the same
/// rows summed in double is a few 2^-24 of sum_i |alpha_i| |p'_i - p_i| + |J_i - I| |beta_i|, plus
/// 2^-24 of the distances to the origin times |J_i - I| (tests/unit/dffd/test_precision.cpp).
/// Compiled for AVX2 + FMA and for baseline x86-64, picked at the first call by what the CPU supports.
void deform_block(const BlockRows& b, const FrameNodes& f, const glm::dvec3* rest, glm::dvec3* out);

}  // namespace handrig
