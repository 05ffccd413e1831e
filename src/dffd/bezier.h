#pragma once
// Farin's cubic Bezier simplex over natural neighbours (DESIGN.md §2, degree 3), in two forms:
// the per-neighbour coefficients that make a frame O(n), and the term-by-term reference sum.
#include <span>

#include <glm/glm.hpp>

namespace handrig {

/// For normalised coordinates v (n entries, sum 1) of neighbours at rest positions p, the scalars
/// alpha and 3-vectors beta with  x' = sum_i alpha_i p'_i + sum_i J_i beta_i  for any deformed
/// positions p' and Jacobians J (corner, edge and inner ordinates as DESIGN.md §2).
void cubic_coefficients(std::span<const double> v, std::span<const glm::dvec3> p, std::span<double> alpha,
                        std::span<glm::dvec3> beta);

/// x' = sum over |K| = 3 of B_K(v) b_K, summed term by term: O(n^3). For tests.
glm::dvec3 cubic_bezier_reference(std::span<const double> v, std::span<const glm::dvec3> p, std::span<const glm::dvec3> deformed,
                            std::span<const glm::dmat3> jacobians);

}  // namespace handrig
