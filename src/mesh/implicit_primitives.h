#pragma once
// Building blocks of implicit solids: approximate signed distances (negative inside, in mesh
// units, gradient of length about 1 near the surface) of a few shapes, and smooth unions of them.
// They are exact where stated; the others are close to the distance near the surface, which is
// all that surface meshing, projection and blending need.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace handrig::implicit {

/// Smooth minimum of two distances with blend radius k >= 0 (quadratic polynomial blend): equal
/// to min(a, b) where they differ by more than k, below it by at most k / 4 where they meet.
/// k = 0 is the plain minimum.
inline double smooth_min(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

/// Smooth maximum, the dual of smooth_min: smooth intersections and subtractions.
inline double smooth_max(double a, double b, double k) { return -smooth_min(-a, -b, k); }

/// Hermite smoothstep from 0 at `edge0` to 1 at `edge1`, clamped outside.
inline double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

/// An orthonormal frame: local coordinates of a point are its components along u, v, w from the
/// origin.
struct Frame {
  glm::dvec3 origin;
  glm::dvec3 u{1, 0, 0}, v{0, 1, 0}, w{0, 0, 1};

  glm::dvec3 local(const glm::dvec3& p) const {
    const glm::dvec3 d = p - origin;
    return {glm::dot(d, u), glm::dot(d, v), glm::dot(d, w)};
  }
};

/// Frame with w along `axis` and v along the part of `up` perpendicular to it (u = v x w).
inline Frame frame_from(const glm::dvec3& origin, const glm::dvec3& axis, const glm::dvec3& up) {
  Frame f;
  f.origin = origin;
  f.w = glm::normalize(axis);
  f.v = glm::normalize(up - f.w * glm::dot(up, f.w));
  f.u = glm::cross(f.v, f.w);
  return f;
}

/// Ellipsoid centred at the local origin with semi-axes r (all > 0), evaluated on local
/// coordinates q (Quilez's bound-corrected approximation: exact on the surface, good near it).
inline double ellipsoid(const glm::dvec3& q, const glm::dvec3& r) {
  const glm::dvec3 a{q.x / r.x, q.y / r.y, q.z / r.z};
  const glm::dvec3 b{a.x / r.x, a.y / r.y, a.z / r.z};
  const double k0 = glm::length(a), k1 = glm::length(b);
  if (k1 == 0) return -std::min({r.x, r.y, r.z});
  return k0 * (k0 - 1) / k1;
}

/// 2-D ellipse with semi-axes (a, b), same approximation as ellipsoid().
inline double ellipse(double x, double y, double a, double b) {
  const double k0 = std::hypot(x / a, y / b), k1 = std::hypot(x / (a * a), y / (b * b));
  if (k1 == 0) return -std::min(a, b);
  return k0 * (k0 - 1) / k1;
}

/// Exact 2-D distance to the rectangle of half extents (hx, hy) with corners rounded by
/// radius rc <= min(hx, hy).
inline double rounded_rectangle(double x, double y, double hx, double hy, double rc) {
  const double qx = std::abs(x) - (hx - rc), qy = std::abs(y) - (hy - rc);
  return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0) - rc;
}

/// Tapered capsule along the local w axis from w = 0 (radius r0) to w = length (radius r1),
/// elliptical in cross-section: half-width r in u and `depth` * r in v, the section's centre
/// shifted by `shift` * r along v; the radius dips by `waist` * r at the middle (a phalanx is
/// narrower between its joints). Approximate distance on local coordinates q.
inline double tapered_capsule(const glm::dvec3& q, double length, double r0, double r1, double depth, double shift,
                              double waist) {
  const double t = std::clamp(q.z / length, 0.0, 1.0);
  const double r = (r0 + (r1 - r0) * t) * (1 - waist * 4 * t * (1 - t));
  const double dv = (q.y - shift * r) / depth;
  return std::sqrt(q.x * q.x + dv * dv + (q.z - t * length) * (q.z - t * length)) - r;
}

}  // namespace handrig::implicit
