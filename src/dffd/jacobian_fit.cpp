#include "dffd/jacobian_fit.h"

#include <Eigen/Dense>

namespace handrig {

glm::dmat3 fit_jacobian(const glm::dvec3& p, const glm::dvec3& q, std::span<const glm::dvec3> rest_neighbors,
                  std::span<const glm::dvec3> deformed_neighbors) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();  // sum d d^T
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();  // sum d' d^T
  for (std::size_t j = 0; j < rest_neighbors.size(); ++j) {
    const glm::dvec3 a = rest_neighbors[j] - p, b = deformed_neighbors[j] - q;
    const Eigen::Vector3d d(a.x, a.y, a.z), e(b.x, b.y, b.z);
    M += d * d.transpose();
    B += e * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
  if (!(ev(2) > 0) || ev(0) <= 1e-10 * ev(2)) return glm::dmat3(1.0);
  const Eigen::Matrix3d A = B * M.inverse();
  glm::dmat3 out;  // column-major: out[c][r] is row r, column c
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[c][r] = A(r, c);
  return out;
}

}  // namespace handrig
