#include "rig/skeleton_fit.h"

#include <unordered_map>

namespace handrig {
namespace {

struct Axis {
  Vec3 center;
  Vec3 direction;  ///< unit, a -> b
};

}  // namespace

Skeleton fit_skeleton_to_wrinkles(const Rig& rig) {
  Skeleton fitted = rig.skeleton;
  std::unordered_map<int, Vec3> position;
  for (const RigPoint& p : rig.points) position[p.id] = p.position;

  // Each wrinkle's axis, following axis_from links (acyclic: the reader checks).
  std::vector<std::optional<Axis>> axes(rig.wrinkles.size());
  const auto axis_of = [&](std::size_t w, auto&& self) -> Axis {
    if (axes[w]) return *axes[w];
    const Wrinkle& wrinkle = rig.wrinkles[w];
    Axis axis;
    if (wrinkle.axis_points) {
      const Vec3 a = position.at(wrinkle.axis_points->first);
      const Vec3 b = position.at(wrinkle.axis_points->second);
      axis = {(a + b) * 0.5, normalized(b - a)};
    } else {
      axis = self(static_cast<std::size_t>(*rig.wrinkle_index(*wrinkle.axis_from)), self);
    }
    axes[w] = axis;
    return axis;
  };

  for (std::size_t w = 0; w < rig.wrinkles.size(); ++w) {
    const Wrinkle& wrinkle = rig.wrinkles[w];
    const int j = *fitted.find(wrinkle.joint);
    const int d = wrinkle.dof ? *fitted.find_dof(j, *wrinkle.dof) : 0;
    const Joint& before = rig.skeleton.joint(j);
    const Axis axis = axis_of(w, axis_of);
    Vec3 direction = axis.direction;
    if (dot(direction, before.dofs[d].axis) < 0) direction = -direction;
    Vec3 center = axis.center;
    if (wrinkle.axis_from) center = axis.center + direction * dot(before.center - axis.center, direction);
    fitted.set_center(j, center);
    fitted.set_axis(j, d, direction);
    if (before.dofs.size() == 2) {
      const int other = 1 - d;
      const Vec3 old = before.dofs[other].axis;
      const Vec3 orthogonal = old - direction * dot(old, direction);
      if (norm(orthogonal) > 1e-9) fitted.set_axis(j, other, normalized(orthogonal));
    }
  }
  return fitted;
}

}  // namespace handrig
