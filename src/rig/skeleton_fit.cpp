#include "rig/skeleton_fit.h"

#include <unordered_map>

namespace handrig {
namespace {

struct Axis {
  glm::dvec3 center;
  glm::dvec3 direction;  ///< unit, a -> b
};

}  // namespace

Skeleton fit_skeleton_to_wrinkles(const Rig& rig) {
  Skeleton fitted = rig.skeleton;
  std::unordered_map<int, glm::dvec3> position;
  for (const RigPoint& p : rig.points) position[p.id] = p.position;

  // Each wrinkle's axis, following axis_from links (acyclic: the reader checks).
  std::vector<std::optional<Axis>> axes(rig.wrinkles.size());
  const auto axis_of = [&](std::size_t w, auto&& self) -> Axis {
    if (axes[w]) return *axes[w];
    const Wrinkle& wrinkle = rig.wrinkles[w];
    Axis axis;
    if (wrinkle.axis_points) {
      const glm::dvec3 a = position.at(wrinkle.axis_points->first);
      const glm::dvec3 b = position.at(wrinkle.axis_points->second);
      axis = {(a + b) * 0.5, glm::normalize(b - a)};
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
    glm::dvec3 direction = axis.direction;
    if (glm::dot(direction, before.dofs[d].axis) < 0) direction = -direction;
    glm::dvec3 center = axis.center;
    if (wrinkle.axis_from) center = axis.center + direction * glm::dot(before.center - axis.center, direction);
    fitted.set_center(j, center);
    fitted.set_axis(j, d, direction);
    if (before.dofs.size() == 2) {
      const int other = 1 - d;
      const glm::dvec3 old = before.dofs[other].axis;
      const glm::dvec3 orthogonal = old - direction * glm::dot(old, direction);
      if (glm::length(orthogonal) > 1e-9) fitted.set_axis(j, other, glm::normalize(orthogonal));
    }
  }
  return fitted;
}

}  // namespace handrig
