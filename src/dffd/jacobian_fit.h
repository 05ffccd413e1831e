#pragma once
// Least-squares estimate of the linear part of a control point's motion from its neighbours'.
#include <span>

#include <glm/glm.hpp>

namespace handrig {

/// The 3x3 matrix A minimising sum_j |A (p_j - p) - (q_j - q)|^2, where p, q are the point at rest
/// and deformed and p_j, q_j its neighbours'. Identity when the rest offsets do not span 3D.
glm::dmat3 fit_jacobian(const glm::dvec3& p, const glm::dvec3& q, std::span<const glm::dvec3> rest_neighbors,
                  std::span<const glm::dvec3> deformed_neighbors);

}  // namespace handrig
