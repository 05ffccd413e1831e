#pragma once
// The skin of the procedural hand as an implicit solid: a smooth union of a palm, its thenar and
// hypothenar eminences, knuckles and pads, four three-segment fingers and a thumb, laid out by a
// HandLayout. Its value approximates the signed distance to the skin in cm (negative inside); the
// stump of the forearm reaches y = -2 and is cut off at y = 0 by the mesher.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "mesh/hand_layout.h"
#include "mesh/implicit_primitives.h"

namespace handrig::hand_detail {

class HandShape {
 public:
  explicit HandShape(const HandLayout& layout);

  /// Approximate signed distance to the skin at p, cm; negative inside.
  double operator()(const glm::dvec3& p) const;
  /// Gradient of operator() by central differences (length about 1 near the skin).
  glm::dvec3 gradient(const glm::dvec3& p) const;

  /// A sphere that holds the whole solid with a margin: the value is positive on it.
  glm::dvec3 bound_center() const { return {-1.0, 8.0, -0.5}; }
  double bound_radius() const { return 13.5; }

 private:
  /// An ellipsoid in its own frame.
  struct Blob {
    Blob(const implicit::Frame& f, const glm::dvec3& r)
        : frame(f), radii(r), r_min(std::min({r.x, r.y, r.z})), r_max(std::max({r.x, r.y, r.z})) {}
    implicit::Frame frame;
    glm::dvec3 radii;
    double r_min, r_max;
    double value(const glm::dvec3& p) const { return implicit::ellipsoid(frame.local(p), radii); }
    /// A lower bound of value(p), cheap: parts whose bound exceeds what they are blended with
    /// by more than the blend radius cannot change the result and are skipped.
    double lower_bound(const glm::dvec3& p) const {
      const double d = glm::distance(p, frame.origin);
      return d >= r_max ? r_min * (d / r_max - 1) : -r_max;
    }
  };
  /// One segment of a digit: a tapered elliptical capsule in the segment's frame (w along the
  /// bone, v dorsal).
  struct Segment {
    implicit::Frame frame;
    double length, r0, r1, depth, shift, waist;
    double value(const glm::dvec3& p) const {
      return implicit::tapered_capsule(frame.local(p), length, r0, r1, depth, shift, waist);
    }
    /// At least the distance to its (shifted) axis minus its larger radius: the section is
    /// scaled up across the depth, never down.
    double lower_bound(const glm::dvec3& p) const {
      return glm::distance(p, frame.origin + frame.w * (0.5 * length)) -
             (0.5 * length + std::max(r0, r1) * (1 + std::abs(shift)));
    }
  };
  struct DigitParts {
    std::vector<Segment> segments;
    std::vector<Blob> pads;
    std::vector<Blob> nails;
    /// Lower bound of the digit's value from the distance d to `bound_center`: at least
    /// d - segment_reach from the segments, pad_ratio * (d - pad_reach) beyond pad_reach from
    /// the pads (see Blob::lower_bound), less what the smooth unions can take off.
    glm::dvec3 bound_center;
    double segment_reach = 0, pad_reach = 0, pad_ratio = 1, pad_depth = 0, blend_loss = 0;
    double lower_bound(const glm::dvec3& p) const {
      const double d = glm::distance(p, bound_center);
      const double pads = d >= pad_reach ? pad_ratio * (d - pad_reach) : -pad_depth;
      return std::min(d - segment_reach, pads) - blend_loss;
    }
  };
  /// Blob smooth-unioned into the palm with blend radius `blend`.
  struct PalmPart {
    Blob blob;
    double blend;
  };
  /// A long thin ridge under the skin of the back of the hand, smooth-unioned into the palm.
  struct Tendon {
    Segment segment;
    double blend;
  };

  double palm(const glm::dvec3& p) const;
  double palm_body(const glm::dvec3& p) const;
  double palm_top(double x) const;
  static double digit(const DigitParts& d, const glm::dvec3& p);
  static void bound_digit(DigitParts& parts, const Digit& d);

  std::vector<PalmPart> palm_parts_;
  std::vector<Tendon> tendons_;
  std::vector<DigitParts> fingers_;
  DigitParts thumb_;
  std::array<double, 4> knuckle_x_{}, knuckle_y_{};
};

}  // namespace handrig::hand_detail
