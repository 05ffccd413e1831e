#include "bake/sample_poses.h"

#include <random>

namespace handrig {
namespace {

/// Appends poses with DOF (a, da) and DOF (b, db) at the corners of their limits.
void add_corners(const Skeleton& s, int a, int b, std::vector<JointAngles>& out) {
  for (std::size_t da = 0; da < s.joint(a).dofs.size(); ++da)
    for (std::size_t db = 0; db < s.joint(b).dofs.size(); ++db) {
      const Dof& A = s.joint(a).dofs[da];
      const Dof& B = s.joint(b).dofs[db];
      for (const double x : {A.min, A.max})
        for (const double y : {B.min, B.max}) {
          if (x == 0 && y == 0) continue;
          JointAngles p = s.rest_angles();
          p[a][da] = x;
          p[b][db] = y;
          out.push_back(p);
        }
    }
}

}  // namespace

std::vector<JointAngles> random_poses(const Skeleton& skeleton, int count, std::uint32_t seed) {
  std::mt19937_64 random(seed);
  std::vector<JointAngles> out;
  for (int i = 0; i < count; ++i) {
    JointAngles p = skeleton.rest_angles();
    for (std::size_t j = 0; j < skeleton.size(); ++j)
      for (std::size_t d = 0; d < skeleton.joint(j).dofs.size(); ++d) {
        const Dof& dof = skeleton.joint(j).dofs[d];
        const double u = static_cast<double>(random() >> 11) * 0x1.0p-53;  // [0, 1), the same everywhere
        p[j][d] = dof.min + (dof.max - dof.min) * u;
      }
    out.push_back(p);
  }
  return out;
}

std::vector<JointAngles> sample_poses(const Skeleton& skeleton, int random_count, std::uint32_t seed) {
  const int n = static_cast<int>(skeleton.size());
  std::vector<JointAngles> out{skeleton.rest_angles()};
  for (int j = 0; j < n; ++j)
    for (std::size_t d = 0; d < skeleton.joint(j).dofs.size(); ++d) {
      const Dof& dof = skeleton.joint(j).dofs[d];
      for (const double a : {dof.min, dof.min / 2, dof.max / 2, dof.max}) {
        if (a == 0) continue;
        JointAngles p = skeleton.rest_angles();
        p[j][d] = a;
        out.push_back(p);
      }
    }
  for (int j = 0; j < n; ++j) {  // a joint's two DOFs together, across the grid of their ranges
      const std::vector<Dof>& dofs = skeleton.joint(j).dofs;
      if (dofs.size() != 2) continue;
      for (const double a : {dofs[0].min, dofs[0].min / 2, dofs[0].max / 2, dofs[0].max})
        for (const double b : {dofs[1].min, dofs[1].min / 2, dofs[1].max / 2, dofs[1].max}) {
          if (a == 0 || b == 0) continue;
          JointAngles p = skeleton.rest_angles();
          p[j] = {a, b};
          out.push_back(p);
        }
    }
  for (int j = 0; j < n; ++j)
    if (skeleton.joint(j).parent >= 0) add_corners(skeleton, skeleton.joint(j).parent, j, out);
  for (int j = 0; j < n; ++j)
    for (int k = j + 1; k < n; ++k)
      if (skeleton.joint(k).parent == skeleton.joint(j).parent) {
        add_corners(skeleton, j, k, out);  // the next sibling in joint order
        break;
      }
  JointAngles fist = skeleton.rest_angles(), half = fist, spread_in = fist, spread_out = fist;
  for (int j = 0; j < n; ++j) {
    const std::vector<Dof>& dofs = skeleton.joint(j).dofs;
    fist[j][0] = dofs[0].max;
    half[j][0] = dofs[0].max / 2;
    if (dofs.size() > 1) {
      spread_in[j][1] = dofs[1].min;
      spread_out[j][1] = dofs[1].max;
    }
  }
  out.insert(out.end(), {fist, half, spread_in, spread_out});
  for (JointAngles p : {spread_in, spread_out}) {
    for (int j = 0; j < n; ++j) p[j][0] = half[j][0];
    out.push_back(p);
  }
  const std::vector<JointAngles> random = random_poses(skeleton, random_count, seed);
  out.insert(out.end(), random.begin(), random.end());
  return out;
}

}  // namespace handrig
