#include "dffd/bezier.h"

namespace handrig {

void cubic_coefficients(std::span<const double> v, std::span<const glm::dvec3> p, std::span<double> alpha,
                        std::span<glm::dvec3> beta) {
  // With X = sum v_j p_j, Y = sum v_j^2 p_j, Q = sum v_j^2 and sum v_j = 1, collecting the
  // Bernstein terms that hold p'_l or J_l gives (derivation in docs/dffd-math.md):
  //   alpha_l = v^3 + 3 v^2 (1 - v) + v ((1 - v)^2 - Q + v^2)
  //   beta_l  = v^2 (X - p_l) + v/2 ((1 - v)(X - p_l) - (Y - Q p_l))
  glm::dvec3 X, Y;
  double Q = 0;
  for (std::size_t j = 0; j < v.size(); ++j) {
    X += v[j] * p[j];
    Y += (v[j] * v[j]) * p[j];
    Q += v[j] * v[j];
  }
  for (std::size_t l = 0; l < v.size(); ++l) {
    const double a = v[l], r = 1.0 - a;
    alpha[l] = a * a * a + 3.0 * a * a * r + a * (r * r - Q + a * a);
    const glm::dvec3 d = X - p[l];
    beta[l] = (a * a) * d + (0.5 * a) * (r * d - (Y - Q * p[l]));
  }
}

glm::dvec3 cubic_bezier_reference(std::span<const double> v, std::span<const glm::dvec3> p, std::span<const glm::dvec3> deformed,
                            std::span<const glm::dmat3> jacobians) {
  const std::size_t n = v.size();
  auto edge = [&](std::size_t i, std::size_t j) { return deformed[i] + (1.0 / 3.0) * (jacobians[i] * (p[j] - p[i])); };
  glm::dvec3 x;
  for (std::size_t i = 0; i < n; ++i) {
    x += (v[i] * v[i] * v[i]) * deformed[i];
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) x += (3.0 * v[i] * v[i] * v[j]) * edge(i, j);
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const glm::dvec3 a = (edge(i, j) + edge(i, k) + edge(j, i) + edge(j, k) + edge(k, i) + edge(k, j)) * (1.0 / 6.0);
        const glm::dvec3 c = (deformed[i] + deformed[j] + deformed[k]) * (1.0 / 3.0);
        x += (6.0 * v[i] * v[j] * v[k]) * (1.5 * a - 0.5 * c);
      }
  return x;
}

}  // namespace handrig
