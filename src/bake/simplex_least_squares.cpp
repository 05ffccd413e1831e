#include "bake/simplex_least_squares.h"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

namespace handrig {
namespace {

/// The minimiser over the plane sum w = 1 with only the indices in `set` free (others 0).
Eigen::VectorXd solve_on(const Eigen::MatrixXd& G, const Eigen::VectorXd& h, const std::vector<int>& set) {
  const int p = static_cast<int>(set.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(p + 1, p + 1);
  Eigen::VectorXd r(p + 1);
  for (int a = 0; a < p; ++a) {
    for (int b = 0; b < p; ++b) K(a, b) = G(set[a], set[b]);
    K(a, p) = K(p, a) = 1;
    r(a) = h(set[a]);
  }
  r(p) = 1;
  const Eigen::VectorXd x = K.fullPivLu().solve(r);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(G.rows());
  for (int a = 0; a < p; ++a) z(set[a]) = x(a);
  return z;
}

}  // namespace

std::vector<double> simplex_least_squares(std::span<const double> Gs, std::span<const double> hs) {
  const int m = static_cast<int>(hs.size());
  if (m == 0 || Gs.size() != hs.size() * hs.size()) throw std::invalid_argument("simplex_least_squares: bad sizes");
  const Eigen::MatrixXd G = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(Gs.data(), m, m);
  const Eigen::VectorXd h = Eigen::Map<const Eigen::VectorXd>(hs.data(), m);
  // Start at the best corner of the simplex.
  int best = 0;
  for (int i = 1; i < m; ++i)
    if (0.5 * G(i, i) - h(i) < 0.5 * G(best, best) - h(best)) best = i;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(m);
  w(best) = 1;
  std::vector<int> set{best};
  const double scale = std::max(G.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  for (int iteration = 0; iteration < 10 * m + 10; ++iteration) {
    // Optimal on the current set? Then the multipliers of the others decide.
    const Eigen::VectorXd z = solve_on(G, h, set);
    bool inside = true;
    for (const int i : set) inside = inside && z(i) > 0;
    if (inside) {
      w = z;
      const Eigen::VectorXd grad = G * w - h;
      const double mu = -grad(set.front());
      int enter = -1;
      double most = -1e-12 * scale;
      for (int i = 0; i < m; ++i) {
        if (std::find(set.begin(), set.end(), i) != set.end()) continue;
        const double nu = grad(i) + mu;
        if (nu < most) most = nu, enter = i;
      }
      if (enter < 0) break;
      set.push_back(enter);
      continue;
    }
    // Step towards z until a weight reaches zero; drop it.
    double alpha = 1;
    for (const int i : set)
      if (z(i) <= 0) alpha = std::min(alpha, w(i) / (w(i) - z(i)));
    w += alpha * (z - w);
    std::erase_if(set, [&](int i) { return w(i) <= 1e-15; });
    for (int i = 0; i < m; ++i)
      if (std::find(set.begin(), set.end(), i) == set.end()) w(i) = 0;
    if (set.empty()) {  // cannot happen with sum w = 1; keep the best corner
      set = {best};
      w.setZero();
      w(best) = 1;
    }
  }
  std::vector<double> out(m);
  double total = 0;
  for (int i = 0; i < m; ++i) total += out[i] = std::max(w(i), 0.0);
  for (double& x : out) x /= total;
  return out;
}

}  // namespace handrig
