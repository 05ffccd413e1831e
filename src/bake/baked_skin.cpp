#include "bake/baked_skin.h"

#include <algorithm>

namespace handrig {

void knot_hats(const std::vector<double>& knots, double a, std::span<double> out) {
  const std::size_t n = knots.size();
  std::fill(out.begin(), out.end(), 0.0);
  if (a <= knots.front()) {
    out[0] = 1;
    return;
  }
  if (a >= knots.back()) {
    out[n - 1] = 1;
    return;
  }
  const std::size_t k = std::upper_bound(knots.begin(), knots.end(), a) - knots.begin();
  const double s = (a - knots[k - 1]) / (knots[k] - knots[k - 1]);
  out[k - 1] = 1 - s;
  out[k] = s;
}

double evaluate_driver(const CorrectiveDriver& d, const JointAngles& angles) {
  std::vector<double> h(d.angles.size());
  knot_hats(d.angles, angles[d.joint][d.dof], h);
  if (d.dof2 < 0) {
    double w = 0;
    for (std::size_t i = 0; i < h.size(); ++i) w += h[i] * d.values[i];
    return w;
  }
  std::vector<double> g(d.angles2.size());
  knot_hats(d.angles2, angles[d.second_joint()][d.dof2], g);
  double w = 0;
  for (std::size_t i = 0; i < h.size(); ++i)
    for (std::size_t k = 0; k < g.size(); ++k) w += h[i] * g[k] * d.values[i * g.size() + k];
  return w;
}

double corrective_weight(const Corrective& corrective, const JointAngles& angles) {
  double w = 0;
  for (const CorrectiveDriver& d : corrective.drivers) w += evaluate_driver(d, angles);
  return w;
}

void evaluate_baked_skin(const BakedSkin& skin, std::span<const glm::dvec3> rest, const Skeleton& skeleton,
                         const JointAngles& angles, bool with_correctives, std::span<glm::dvec3> out) {
  std::vector<glm::dvec3> morphed(rest.begin(), rest.end());
  if (with_correctives)
    for (const Corrective& c : skin.correctives) {
      const double m = corrective_weight(c, angles);
      if (m == 0) continue;
      for (std::size_t i = 0; i < c.vertices.size(); ++i) morphed[c.vertices[i]] += c.deltas[i] * m;
    }
  const std::vector<Rigid> world = forward_kinematics(skeleton, angles);
  const BakedWeights& w = skin.weights;
  const int n = w.influences;
  for (std::size_t v = 0; v < rest.size(); ++v) {
    glm::dvec3 x;
    for (int k = 0; k < n; ++k) {
      const double wk = w.weights[v * n + k];
      if (wk == 0) continue;
      const int j = w.joints[v * n + k];
      x += (j < 0 ? morphed[v] : world[j](morphed[v])) * wk;
    }
    out[v] = x;
  }
}

}  // namespace handrig
