#include "bake/baked_skin.h"

#include <algorithm>

namespace handrig {

double evaluate_driver(const CorrectiveDriver& driver, double angle) {
  const std::vector<double>& a = driver.angles;
  if (angle <= a.front()) return driver.values.front();
  if (angle >= a.back()) return driver.values.back();
  const std::size_t k = std::upper_bound(a.begin(), a.end(), angle) - a.begin();
  const double s = (angle - a[k - 1]) / (a[k] - a[k - 1]);
  return driver.values[k - 1] + (driver.values[k] - driver.values[k - 1]) * s;
}

double corrective_weight(const Corrective& corrective, const JointAngles& angles) {
  double w = 0;
  for (const CorrectiveDriver& d : corrective.drivers) w += evaluate_driver(d, angles[d.joint][d.dof]);
  return w;
}

void evaluate_baked_skin(const BakedSkin& skin, std::span<const Vec3> rest, const Skeleton& skeleton,
                         const JointAngles& angles, bool with_correctives, std::span<Vec3> out) {
  std::vector<Vec3> morphed(rest.begin(), rest.end());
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
    Vec3 x;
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
