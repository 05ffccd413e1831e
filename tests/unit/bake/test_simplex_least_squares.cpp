// The simplex-constrained least squares (src/bake/simplex_least_squares.h): its answers satisfy the
// optimality (KKT) conditions on random problems, and known cases come out exactly.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <numeric>
#include <random>

#include "bake/simplex_least_squares.h"

namespace handrig {
namespace {

TEST(SimplexLeastSquares, ProjectsOntoTheSimplex) {
  // G = I, h = y: the Euclidean projection of y onto the simplex.
  const std::vector<double> G{1, 0, 0, 0, 1, 0, 0, 0, 1};
  const std::vector<double> w = simplex_least_squares(G, std::vector<double>{0.6, 0.5, -2});
  EXPECT_NEAR(w[0], 0.55, 1e-12);
  EXPECT_NEAR(w[1], 0.45, 1e-12);
  EXPECT_EQ(w[2], 0);
  const std::vector<double> corner = simplex_least_squares(G, std::vector<double>{5, 0, 0});
  EXPECT_EQ(corner[0], 1);
}

TEST(SimplexLeastSquares, MeetsTheOptimalityConditionsOnRandomProblems) {
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 1 + trial % 9, rows = 3 * m + 2;
    Eigen::MatrixXd A(rows, m);
    Eigen::VectorXd b(rows);
    for (int r = 0; r < rows; ++r) {
      b(r) = normal(random);
      for (int c = 0; c < m; ++c) A(r, c) = normal(random);
    }
    const Eigen::MatrixXd G = A.transpose() * A;
    const Eigen::VectorXd h = A.transpose() * b;
    std::vector<double> g(m * m), hv(h.data(), h.data() + m);
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < m; ++c) g[r * m + c] = G(r, c);
    const std::vector<double> w = simplex_least_squares(g, hv);
    ASSERT_EQ(static_cast<int>(w.size()), m);
    EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-12);
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(w.data(), m);
    const Eigen::VectorXd grad = G * x - h;
    // On the support the gradient is one value mu; off it, at least mu.
    double mu = 0;
    int support = 0;
    for (int i = 0; i < m; ++i) {
      EXPECT_GE(w[i], 0);
      if (w[i] > 0) mu += grad(i), ++support;
    }
    ASSERT_GT(support, 0);
    mu /= support;
    const double tol = 1e-8 * (1 + G.norm());
    for (int i = 0; i < m; ++i) {
      if (w[i] > 0)
        EXPECT_NEAR(grad(i), mu, tol) << "trial " << trial;
      else
        EXPECT_GE(grad(i), mu - tol) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace handrig
