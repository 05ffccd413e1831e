#pragma once
// The one rule for every number handrig reads (mesh files, rig, pose, skeleton and DFFD job files,
// the editor's commands and scripts): it must be finite and of magnitude at most kMaxMagnitude.
// Weights (control points' and inflation curves') must also be at least kMinWeight.
//
// Why 1e12: coordinates (mesh units), joint centres, offsets, DOF limits and angles (degrees)
// up to 1e12 keep all the arithmetic downstream finite and meaningful in double precision.
// Squared distances reach 4e24; the in-sphere determinant of the Delaunay freeze (degree 5 in
// differences of coordinates) reaches (2e12)^5 = 3.2e61 and Watson's volumes (degree 3) 8e36, far
// below double's 1.8e308; rotating a point about a centre 1e12 away keeps it within 3e12; the
// cubic Bezier simplex multiplies a coordinate by at most three rational coordinates (each <= 1).
// Weights enter the rational coordinates as w_k u_k / sum_j w_j u_j and, for the precomputed
// one-weight case, as (1 + (w - 1) u)^3: with 1e-12 <= w <= 1e12 the ratio of two weights is at
// most 1e24 and the cube at most 1e36, so neither overflows, and no sum of weighted coordinates
// underflows to zero. An angle of 1e12 degrees still has an exact remainder modulo 360 in double.
// 1e308, the value that broke things in practice, is far beyond all of these; 1e12 cm is 10 million
// km, beyond any hand.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "dffd/error.h"

namespace handrig {

inline constexpr double kMaxMagnitude = 1e12;
inline constexpr double kMinWeight = 1e-12;

/// Why `x` breaks the rule (finite, |x| <= kMaxMagnitude), or nullopt when it keeps it.
inline std::optional<std::string> magnitude_problem(double x) {
  if (std::isnan(x)) return "not a number (NaN)";
  if (!std::isfinite(x)) return "not finite";
  if (std::fabs(x) > kMaxMagnitude) return "beyond the limit of 1e12 in magnitude that handrig accepts";
  return std::nullopt;
}

/// Why `w` is not a usable weight (in [kMinWeight, kMaxMagnitude]), or nullopt.
inline std::optional<std::string> weight_problem(double w) {
  if (auto m = magnitude_problem(w)) return m;
  if (!(w > 0)) return "weight must be greater than 0";
  if (w < kMinWeight) return "weight must be at least 1e-12";
  return std::nullopt;
}

/// `x` as the shortest "%g" text that tells it apart, for messages.
inline std::string number_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

/// Throws InputError "`what`: PROBLEM, got X" unless `x` keeps the rule.
inline void require_magnitude(double x, const std::string& what) {
  if (const auto problem = magnitude_problem(x)) throw InputError(what + ": " + *problem + ", got " + number_text(x));
}
/// The same for the three coordinates of `v` (anything with x, y and z).
template <class V>
void require_magnitude_xyz(const V& v, const std::string& what) {
  for (const double c : {v.x, v.y, v.z}) require_magnitude(c, what);
}
/// Throws InputError "`what`: PROBLEM, got W" unless `w` is a usable weight.
inline void require_weight(double w, const std::string& what) {
  if (const auto problem = weight_problem(w)) throw InputError(what + ": " + *problem + ", got " + number_text(w));
}

}  // namespace handrig
