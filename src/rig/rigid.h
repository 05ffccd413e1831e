#pragma once
// Rigid motions of the skeleton: x -> R x + t, in mesh units; rotations by the right-hand rule.
#include <glm/glm.hpp>

namespace handrig {

/// x -> rotation * x + translation. Default: the identity.
struct Rigid {
  glm::dmat3 rotation;
  glm::dvec3 translation;

  glm::dvec3 operator()(const glm::dvec3& x) const { return rotation * x + translation; }
  /// (a * b)(x) = a(b(x)).
  friend Rigid operator*(const Rigid& a, const Rigid& b) {
    return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
  }
};

/// Rotation by `degrees` about the unit vector `axis`, counter-clockwise seen from the axis's tip
/// (right-hand rule): glm::rotate.
glm::dmat3 axis_rotation(const glm::dvec3& axis, double degrees);

/// The rotation `rotation` about the point `center`: x -> center + rotation (x - center).
inline Rigid rotation_about(const glm::dvec3& center, const glm::dmat3& rotation) {
  return {rotation, center - rotation * center};
}

}  // namespace handrig
