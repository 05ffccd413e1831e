#include "bake/correctives.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>


namespace handrig {
namespace {

/// A driver being fitted: one DOF, or two (of one joint or of two) on a grid.
struct DriverSpec {
  std::vector<std::pair<int, int>> dofs;   // (joint, dof): 1 or 2
  std::vector<std::vector<double>> knots;  // per DOF
  std::size_t features() const { return dofs.size() == 1 ? knots[0].size() : knots[0].size() * knots[1].size(); }
  /// The hats (products of two on a grid) at `angles`.
  std::vector<double> raw(const JointAngles& a) const {
    std::vector<double> h(knots[0].size());
    knot_hats(knots[0], a[dofs[0].first][dofs[0].second], h);
    if (dofs.size() == 1) return h;
    std::vector<double> g(knots[1].size()), f(h.size() * g.size());
    knot_hats(knots[1], a[dofs[1].first][dofs[1].second], g);
    for (std::size_t i = 0; i < h.size(); ++i)
      for (std::size_t k = 0; k < g.size(); ++k) f[i * g.size() + k] = h[i] * g[k];
    return f;
  }
  /// The basis at `angles` minus the basis at rest (`rest`), into out[0 .. features()).
  void basis(const JointAngles& angles, const JointAngles& rest, double* out) const {
    const std::vector<double> f = raw(angles), f0 = raw(rest);
    for (std::size_t i = 0; i < f.size(); ++i) out[i] = f[i] - f0[i];
  }
};

std::vector<double> dof_knots(const Dof& dof, int count) {
  std::vector<double> knots;
  for (int k = 0; k < count; ++k) knots.push_back(dof.min + (dof.max - dof.min) * k / (count - 1));
  if (dof.min < 0 && dof.max > 0) knots.push_back(0);
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end(), [&](double a, double b) { return b - a < 1e-9 * (dof.max - dof.min); }),
              knots.end());
  return knots;
}

std::vector<int> moving_dofs(const Skeleton& s, int j) {
  std::vector<int> moving;
  for (std::size_t d = 0; d < s.joint(j).dofs.size(); ++d)
    if (s.joint(j).dofs[d].max > s.joint(j).dofs[d].min) moving.push_back(static_cast<int>(d));
  return moving;
}

/// The region's joint and its parent drive through a grid of their two DOFs (where they have
/// two), its children and siblings through one table per DOF, and each of its neighbours
/// (neighbour_joints: the joint of the digit beside it) through one table per DOF and a grid of
/// its first DOF with the joint's first (what two fingers' bends do together at the web).
std::vector<DriverSpec> region_drivers(const Skeleton& s, int joint, int knot_count) {
  const int parent = s.joint(joint).parent;
  std::vector<std::pair<int, bool>> joints{{joint, true}};  // (joint, as a grid)
  if (parent >= 0) joints.push_back({parent, true});
  for (std::size_t j = 0; j < s.size(); ++j)
    if (static_cast<int>(j) != joint && (s.joint(j).parent == joint || (parent >= 0 && s.joint(j).parent == parent)))
      joints.push_back({static_cast<int>(j), false});
  const std::vector<int> neighbours = neighbour_joints(s, joint);
  for (const int k : neighbours) joints.push_back({k, false});
  const auto knots = [&](int j, int d) { return dof_knots(s.joint(j).dofs[d], knot_count); };
  std::vector<DriverSpec> out;
  for (const auto& [j, grid] : joints) {
    const std::vector<int> moving = moving_dofs(s, j);
    if (grid && moving.size() == 2) {
      out.push_back({{{j, moving[0]}, {j, moving[1]}}, {knots(j, moving[0]), knots(j, moving[1])}});
      continue;
    }
    for (const int d : moving) out.push_back({{{j, d}}, {knots(j, d)}});
  }
  const std::vector<int> mine = moving_dofs(s, joint);
  for (const int k : neighbours) {
    const std::vector<int> theirs = moving_dofs(s, k);
    if (mine.empty() || theirs.empty()) continue;
    out.push_back({{{joint, mine[0]}, {k, theirs[0]}}, {knots(joint, mine[0]), knots(k, theirs[0])}});
  }
  return out;
}

struct Component {
  int region;
  double energy;  // sigma^2
  int index;      // in the region's eigen order
  double peak;    // the most of it at one vertex: max_i sigma^2 |v_i|^2, which ranks it
};

}  // namespace

std::vector<int> neighbour_joints(const Skeleton& s, int joint) {
  const int parent = s.joint(joint).parent;
  const int grandparent = parent >= 0 ? s.joint(parent).parent : -1;
  if (grandparent < 0) return {};
  std::vector<std::pair<double, int>> cousins;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const int p = s.joint(k).parent;
    if (p < 0 || p == parent || s.joint(p).parent != grandparent) continue;
    cousins.push_back({glm::distance(s.joint(k).center, s.joint(joint).center), static_cast<int>(k)});
  }
  std::sort(cousins.begin(), cousins.end());
  std::vector<int> out;
  for (const auto& [d, k] : cousins)
    if (d <= 1.5 * cousins.front().first) out.push_back(k);
  return out;
}

std::vector<int> corrective_regions(const Skeleton& skeleton, const BakedWeights& weights) {
  const std::size_t V = weights.vertex_count(), n = weights.influences;
  const int root = skeleton.order().front();
  std::vector<int> out(V, root);
  for (std::size_t v = 0; v < V; ++v) {
    int heaviest = -1;  // the joint of the largest weight
    double most = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (weights.joints[v * n + k] >= 0 && weights.weights[v * n + k] > most)
        heaviest = weights.joints[v * n + k], most = weights.weights[v * n + k];
    int best = -1;
    double best_weight = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const int j = weights.joints[v * n + k];
      const double w = weights.weights[v * n + k];
      if (j < 0 || w < 0.02) continue;
      if (!skeleton.is_ancestor(j, heaviest) && !skeleton.is_ancestor(heaviest, j)) continue;  // another digit's
      if (best < 0 || skeleton.depth(j) > skeleton.depth(best) || (skeleton.depth(j) == skeleton.depth(best) && w > best_weight))
        best = j, best_weight = w;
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

  // PCA per region through the S x S Gram matrix of its residuals (S x 3n, rebuilt when needed).
  const auto residuals_of = [&](std::size_t j) {
    Eigen::MatrixXd X(S, 3 * members[j].size());
    for (std::size_t p = 0; p < S; ++p)
      for (std::size_t i = 0; i < members[j].size(); ++i)
        for (int a = 0; a < 3; ++a) X(p, 3 * i + a) = R[(p * V + members[j][i]) * 3 + a];
    return X;
  };
  std::vector<Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>> eigen(s.size());
  std::vector<Component> components;
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (members[j].empty()) continue;
    const Eigen::MatrixXd X = residuals_of(j);
    eigen[j].compute(X * X.transpose());
    const Eigen::VectorXd& values = eigen[j].eigenvalues();  // increasing
    for (int c = 0; c < std::min<int>(in.count, static_cast<int>(S)); ++c) {
      const int index = static_cast<int>(S) - 1 - c;
      if (!(values(index) > 0)) continue;
      const Eigen::VectorXd d = X.transpose() * eigen[j].eigenvectors().col(index);  // sigma times the unit direction
      double peak = 0;
      for (Eigen::Index i = 0; i + 2 < d.size(); i += 3) peak = std::max(peak, d.segment<3>(i).squaredNorm());
      components.push_back({static_cast<int>(j), values(index), index, peak});
    }
  }
  std::sort(components.begin(), components.end(), [](const Component& a, const Component& b) { return a.peak > b.peak; });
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
    // Features: the drivers' hats (products of two on a grid), each minus its value at rest.
    const std::vector<DriverSpec> drivers = region_drivers(s, static_cast<int>(j), in.knots);
    std::size_t p = 0;
    for (const DriverSpec& d : drivers) p += d.features();
    Eigen::MatrixXd F(S, p);
    std::vector<double> row(p);
    const JointAngles rest = s.rest_angles();
    for (std::size_t q = 0; q < S; ++q) {
      std::size_t col = 0;
      for (const DriverSpec& d : drivers) {
        d.basis(poses[q], rest, row.data() + col);
        col += d.features();
      }
      for (std::size_t c = 0; c < p; ++c) F(q, c) = row[c];
    }
    Eigen::MatrixXd A = F.transpose() * F;
    const double lambda = 1e-2 * std::max(A.trace() / static_cast<double>(p), 1e-12);
    A.diagonal().array() += lambda;
    const Eigen::LDLT<Eigen::MatrixXd> solver(A);
    const Eigen::MatrixXd X = residuals_of(j);
    for (const Component& c : mine) {
      const Eigen::VectorXd u = eigen[j].eigenvectors().col(c.index);
      Eigen::VectorXd coefficient = u * std::sqrt(c.energy);  // X v for the unit direction v = X^T u / sigma
      Eigen::VectorXd direction = X.transpose() * u / std::sqrt(c.energy);
      const double peak = coefficient.cwiseAbs().maxCoeff();
      coefficient /= peak;
      direction *= peak;
      const Eigen::VectorXd theta = solver.solve(F.transpose() * coefficient);
      Corrective corrective;
      corrective.joint = static_cast<int>(j);
      corrective.vertices = members[j];
      for (std::size_t i = 0; i < members[j].size(); ++i)
        corrective.deltas.push_back({direction(3 * i), direction(3 * i + 1), direction(3 * i + 2)});
      // theta . (basis - basis at rest) is the table interpolating theta - theta . basis(rest).
      std::size_t col = 0;
      for (const DriverSpec& d : drivers) {
        const std::size_t n = d.features();
        const std::vector<double> f0 = d.raw(rest);
        double shift = 0;
        for (std::size_t k = 0; k < n; ++k) shift += theta(col + k) * f0[k];
        CorrectiveDriver driver{d.dofs[0].first, d.dofs[0].second, d.knots[0], {}};
        if (d.dofs.size() == 2) {
          driver.dof2 = d.dofs[1].second;
          driver.angles2 = d.knots[1];
          if (d.dofs[1].first != d.dofs[0].first) driver.joint2 = d.dofs[1].first;
        }
        for (std::size_t k = 0; k < n; ++k) driver.values.push_back(theta(col + k) - shift);
        col += n;
        corrective.drivers.push_back(std::move(driver));
      }
      out.push_back(std::move(corrective));
    }
  }
  return out;
}

}  // namespace handrig
