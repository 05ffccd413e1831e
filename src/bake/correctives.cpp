#include "bake/correctives.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace handrig {
namespace {

struct DriverDof {
  int joint, dof;
  std::vector<double> knots;
};

/// The piecewise-linear hat functions of `knots` at `a` (constant beyond the ends).
void hats(const std::vector<double>& knots, double a, double* out) {
  const std::size_t n = knots.size();
  std::fill(out, out + n, 0.0);
  if (a <= knots.front()) { out[0] = 1; return; }
  if (a >= knots.back()) { out[n - 1] = 1; return; }
  const std::size_t k = std::upper_bound(knots.begin(), knots.end(), a) - knots.begin();
  const double s = (a - knots[k - 1]) / (knots[k] - knots[k - 1]);
  out[k - 1] = 1 - s;
  out[k] = s;
}

std::vector<DriverDof> region_drivers(const Skeleton& s, int joint, int knot_count) {
  std::vector<int> joints{joint};
  const int parent = s.joint(joint).parent;
  if (parent >= 0) joints.push_back(parent);
  for (std::size_t j = 0; j < s.size(); ++j)
    if (static_cast<int>(j) != joint && (s.joint(j).parent == joint || (parent >= 0 && s.joint(j).parent == parent)))
      joints.push_back(static_cast<int>(j));
  std::vector<DriverDof> out;
  for (const int j : joints)
    for (std::size_t d = 0; d < s.joint(j).dofs.size(); ++d) {
      const Dof& dof = s.joint(j).dofs[d];
      if (!(dof.max > dof.min)) continue;
      DriverDof driver{j, static_cast<int>(d), {}};
      for (int k = 0; k < knot_count; ++k) driver.knots.push_back(dof.min + (dof.max - dof.min) * k / (knot_count - 1));
      if (dof.min < 0 && dof.max > 0) driver.knots.push_back(0);
      std::sort(driver.knots.begin(), driver.knots.end());
      driver.knots.erase(std::unique(driver.knots.begin(), driver.knots.end(),
                                     [&](double a, double b) { return b - a < 1e-9 * (dof.max - dof.min); }),
                         driver.knots.end());
      out.push_back(driver);
    }
  return out;
}

struct Component {
  int region;
  double energy;  // sigma^2
  int index;      // in the region's eigen order
};

}  // namespace

std::vector<int> corrective_regions(const Skeleton& skeleton, const BakedWeights& weights) {
  const std::size_t V = weights.vertex_count(), n = weights.influences;
  const int root = skeleton.order().front();
  std::vector<int> out(V, root);
  for (std::size_t v = 0; v < V; ++v) {
    int best = -1;
    for (std::size_t k = 0; k < n; ++k) {
      const int j = weights.joints[v * n + k];
      if (j < 0 || weights.weights[v * n + k] < 0.02) continue;
      if (best < 0 || skeleton.depth(j) > skeleton.depth(best)) best = j;
    }
    if (best >= 0) out[v] = best;
  }
  return out;
}

std::vector<Corrective> fit_correctives(const CorrectiveFitInput& in) {
  const Skeleton& s = *in.skeleton;
  const std::vector<JointAngles>& poses = *in.poses;
  const std::vector<float>& R = *in.residuals;
  const std::size_t S = poses.size(), V = in.vertex_count;
  if (in.count <= 0 || S < 2) return {};
  const std::vector<int> region = corrective_regions(s, *in.weights);
  std::vector<std::vector<int>> members(s.size());
  for (std::size_t v = 0; v < V; ++v) members[region[v]].push_back(static_cast<int>(v));

  // PCA per region through the S x S Gram matrix of its residuals.
  std::vector<Eigen::MatrixXd> data(s.size());
  std::vector<Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>> eigen(s.size());
  std::vector<Component> components;
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (members[j].empty()) continue;
    Eigen::MatrixXd& X = data[j];
    X.resize(S, 3 * members[j].size());
    for (std::size_t p = 0; p < S; ++p)
      for (std::size_t i = 0; i < members[j].size(); ++i)
        for (int a = 0; a < 3; ++a) X(p, 3 * i + a) = R[(p * V + members[j][i]) * 3 + a];
    eigen[j].compute(X * X.transpose());
    const Eigen::VectorXd& values = eigen[j].eigenvalues();  // increasing
    for (int c = 0; c < std::min<int>(in.count, static_cast<int>(S)); ++c) {
      const int index = static_cast<int>(S) - 1 - c;
      if (values(index) > 0) components.push_back({static_cast<int>(j), values(index), index});
    }
  }
  std::sort(components.begin(), components.end(), [](const Component& a, const Component& b) { return a.energy > b.energy; });
  double total = 0;
  for (const Component& c : components) total += c.energy;
  std::erase_if(components, [&](const Component& c) { return c.energy < 1e-12 * total; });
  if (components.size() > static_cast<std::size_t>(in.count)) components.resize(in.count);

  std::vector<Corrective> out;
  for (std::size_t j = 0; j < s.size(); ++j) {
    std::vector<Component> mine;
    for (const Component& c : components)
      if (c.region == static_cast<int>(j)) mine.push_back(c);
    if (mine.empty()) continue;
    // Features: the drivers' hats, each minus its value at angle 0.
    const std::vector<DriverDof> drivers = region_drivers(s, static_cast<int>(j), in.knots);
    std::size_t p = 0;
    for (const DriverDof& d : drivers) p += d.knots.size();
    Eigen::MatrixXd F(S, p);
    std::vector<double> at(in.knots + 1), at0(in.knots + 1);
    for (std::size_t q = 0; q < S; ++q) {
      std::size_t col = 0;
      for (const DriverDof& d : drivers) {
        hats(d.knots, poses[q][d.joint][d.dof], at.data());
        hats(d.knots, 0.0, at0.data());
        for (std::size_t k = 0; k < d.knots.size(); ++k) F(q, col++) = at[k] - at0[k];
      }
    }
    Eigen::MatrixXd A = F.transpose() * F;
    const double lambda = 1e-4 * std::max(A.trace() / static_cast<double>(p), 1e-12);
    A.diagonal().array() += lambda;
    const Eigen::LDLT<Eigen::MatrixXd> solver(A);
    for (const Component& c : mine) {
      const Eigen::VectorXd u = eigen[j].eigenvectors().col(c.index);
      Eigen::VectorXd coefficient = u * std::sqrt(c.energy);  // X v for the unit direction v = X^T u / sigma
      Eigen::VectorXd direction = data[j].transpose() * u / std::sqrt(c.energy);
      const double peak = coefficient.cwiseAbs().maxCoeff();
      coefficient /= peak;
      direction *= peak;
      const Eigen::VectorXd theta = solver.solve(F.transpose() * coefficient);
      Corrective corrective;
      corrective.joint = static_cast<int>(j);
      corrective.vertices = members[j];
      for (std::size_t i = 0; i < members[j].size(); ++i)
        corrective.deltas.push_back({direction(3 * i), direction(3 * i + 1), direction(3 * i + 2)});
      std::size_t col = 0;
      for (const DriverDof& d : drivers) {
        hats(d.knots, 0.0, at0.data());
        double shift = 0;
        for (std::size_t k = 0; k < d.knots.size(); ++k) shift += theta(col + k) * at0[k];
        CorrectiveDriver driver{d.joint, d.dof, d.knots, {}};
        for (std::size_t k = 0; k < d.knots.size(); ++k) driver.values.push_back(theta(col + k) - shift);
        col += d.knots.size();
        corrective.drivers.push_back(std::move(driver));
      }
      out.push_back(std::move(corrective));
    }
  }
  return out;
}

}  // namespace handrig
