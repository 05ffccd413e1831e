#pragma once
// Rigid motions of the skeleton: x -> R x + t, in mesh units; rotations by the right-hand rule.
#include "dffd/vec3.h"

namespace handrig {

/// x -> rotation * x + translation. Default: the identity.
struct Rigid {
  Mat3 rotation;
  Vec3 translation;

  Vec3 operator()(const Vec3& x) const { return rotation * x + translation; }
  /// (a * b)(x) = a(b(x)).
  friend Rigid operator*(const Rigid& a, const Rigid& b) {
    return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
  }
};

/// Rotation by `degrees` about the unit vector `axis`, counter-clockwise seen from the axis's tip
/// (right-hand rule), by Rodrigues' formula.
Mat3 axis_rotation(const Vec3& axis, double degrees);

/// The rotation `rotation` about the point `center`: x -> center + rotation (x - center).
inline Rigid rotation_about(const Vec3& center, const Mat3& rotation) {
  return {rotation, center - rotation * center};
}

inline Vec3 normalized(const Vec3& v) { return v / norm(v); }

}  // namespace handrig
