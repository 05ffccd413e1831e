#include "mesh/hand_shape.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace handrig::hand_detail {
namespace {

using implicit::Frame;
using implicit::frame_from;
using implicit::smooth_min;

/// The palm's cross-section at height y: half-width, centre x, and how far it reaches towards the
/// back (+z) and the palm (-z), cm. Between these keys each is a cubic Hermite spline in y whose
/// slopes are the central differences of the keys.
struct PalmSection {
  double y, half_width, center_x, back, front;
};
constexpr PalmSection kPalmSections[] = {
    {-3.0, 2.85, 0.10, 1.85, 1.85}, {0.0, 2.90, 0.10, 1.85, 1.80}, {1.5, 3.10, 0.10, 1.70, 1.60},
    {3.5, 3.60, 0.15, 1.45, 1.35},  {6.0, 4.00, 0.20, 1.25, 1.20}, {8.5, 4.20, 0.15, 1.05, 1.15},
    {10.0, 4.20, 0.10, 1.00, 1.10},
};

PalmSection palm_section(double y) {
  constexpr int n = sizeof(kPalmSections) / sizeof(kPalmSections[0]);
  const auto field = [](const PalmSection& s, int i) {
    const double v[4] = {s.half_width, s.center_x, s.back, s.front};
    return v[i];
  };
  int i = 0;
  while (i < n - 2 && y > kPalmSections[i + 1].y) ++i;
  const PalmSection& a = kPalmSections[i];
  const PalmSection& b = kPalmSections[i + 1];
  const double h = b.y - a.y;
  const double t = std::clamp((y - a.y) / h, 0.0, 1.0);
  const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t;
  const double h01 = -2 * t * t * t + 3 * t * t, h11 = t * t * t - t * t;
  PalmSection out{y, 0, 0, 0, 0};
  double* out_fields[4] = {&out.half_width, &out.center_x, &out.back, &out.front};
  for (int f = 0; f < 4; ++f) {
    const auto slope = [&](int k) {
      const int lo = std::max(k - 1, 0), hi = std::min(k + 1, n - 1);
      return (field(kPalmSections[hi], f) - field(kPalmSections[lo], f)) /
             (kPalmSections[hi].y - kPalmSections[lo].y);
    };
    *out_fields[f] = h00 * field(a, f) + h10 * h * slope(i) + h01 * field(b, f) + h11 * h * slope(i + 1);
  }
  return out;
}

/// Blend radii, cm: between the segments of a digit, and of its pads with them.
constexpr double kSegmentBlend = 0.1, kPadBlend = 0.15, kNailBlend = 0.06;
/// How far a digit's cross-section sits towards its back from the bone, in radii: the joints end
/// up about 45% of the thickness from the palm side once the pads are added.
constexpr double kCoreShift = 0.09;

Frame segment_frame(const Digit& d, int k) { return frame_from(d.chain[k], d.along[k], -d.palmar[k]); }

}  // namespace

void HandShape::bound_digit(DigitParts& parts, const Digit& d) {
  parts.bound_center = (d.chain[0] + d.chain[3]) * 0.5;
  // A segment's value is at least the distance to its (shifted) axis minus its larger radius:
  // its section is scaled up across the depth, never down.
  for (const Segment& s : parts.segments) {
    const glm::dvec3 end = s.frame.origin + s.frame.w * s.length;
    const double reach = std::max(s.r0, s.r1) * (1 + std::abs(s.shift));
    parts.segment_reach = std::max({parts.segment_reach, glm::distance(parts.bound_center, s.frame.origin) + reach,
                                    glm::distance(parts.bound_center, end) + reach});
  }
  std::vector<Blob> blobs = parts.pads;
  blobs.insert(blobs.end(), parts.nails.begin(), parts.nails.end());
  for (const Blob& b : blobs) {
    parts.pad_reach = std::max(parts.pad_reach, glm::distance(parts.bound_center, b.frame.origin) + b.r_max);
    parts.pad_ratio = std::min(parts.pad_ratio, b.r_min / b.r_max);
    parts.pad_depth = std::max(parts.pad_depth, b.r_max);
  }
  // Each smooth union lowers the value by at most a quarter of its blend radius.
  parts.blend_loss = 0.25 * (kSegmentBlend * (parts.segments.size() - 1) + kPadBlend * parts.pads.size() +
                             kNailBlend * parts.nails.size());
}

HandShape::HandShape(const HandLayout& layout) {
  const Digit& thumb = layout.thumb();
  // Thenar eminence: the muscles over the thumb's metacarpal, on its palm side.
  {
    const glm::dvec3 base = thumb.chain[0], head = thumb.chain[1];
    Frame f = frame_from(base + (head - base) * 0.4 + thumb.palmar[0] * 0.55, head - base, -thumb.palmar[0]);
    palm_parts_.push_back({{f, {1.6, 1.4, 2.9}}, 1.2});
    // First web space: the skin between the thumb and the index's metacarpal.
    const Digit& index = layout.digits[1];
    const glm::dvec3 a = thumb.chain[1] + thumb.along[1] * 0.5, b = index.chain[0] - index.along[0] * 1.2;
    palm_parts_.push_back({{frame_from((a + b) * 0.5 + glm::dvec3{0.1, -0.7, -0.3}, b - a, {0, 0, 1}),
                            {1.0, 0.55, 0.5 * glm::distance(a, b)}}, 0.6});
  }
  // Hypothenar eminence along the little-finger edge of the palm.
  palm_parts_.push_back({{frame_from({2.85, 4.2, -0.55}, {0.12, 1, 0}, {0, 0, 1}), {1.3, 1.1, 3.6}}, 1.0});

  for (int i = 0; i < 4; ++i) {
    const Digit& d = layout.digits[i + 1];
    const glm::dvec3 mcp = d.chain[0];
    const double r = d.radius[0];
    knuckle_x_[i] = mcp.x;
    knuckle_y_[i] = mcp.y;
    // Knuckle: the metacarpal head under the skin of the back of the hand.
    palm_parts_.push_back(
        {{frame_from(mcp + glm::dvec3{0, 0, 0.5}, d.along[0], {0, 0, 1}), {0.72 * r, 0.78 * r, 0.85 * r}}, 0.4});
    // Extensor tendon from the knuckle towards the middle of the wrist.
    const glm::dvec3 tendon_end = {0.3 * mcp.x, 1.5, 1.45};
    const glm::dvec3 tendon_start = mcp + glm::dvec3{0, -0.4, 1.0};
    tendons_.push_back({{frame_from(tendon_end, tendon_start - tendon_end, {0, 0, 1}),
                         glm::distance(tendon_start, tendon_end), 0.2, 0.16, 0.5, 0, 0},
                        0.5});
    // Distal palmar pad under the metacarpal head.
    palm_parts_.push_back(
        {{frame_from(mcp + glm::dvec3{0, 0.45, -0.5}, d.along[0], {0, 0, 1}), {0.95 * r, 0.62, 1.25}}, 0.5});
    // Web between this finger and the next, up to a third of the proximal phalanges.
    if (i < 3) {
      const Digit& e = layout.digits[i + 2];
      const glm::dvec3 a = d.chain[0] + d.along[0] * 0.7, b = e.chain[0] + e.along[0] * 0.7;
      const double half_gap = 0.5 * glm::distance(a, b);
      palm_parts_.push_back(
          {{frame_from((a + b) * 0.5 + glm::dvec3{0, 0, -0.2}, d.along[0] + e.along[0], {0, 0, 1}), {half_gap, 0.5, 0.95}},
           0.6});
    }
  }

  const auto make_digit = [](const Digit& d, bool pad_on_first) {
    DigitParts parts;
    for (int k = 0; k < 3; ++k) {
      const double length = glm::distance(d.chain[k], d.chain[k + 1]);
      parts.segments.push_back({segment_frame(d, k), length, d.radius[k], d.radius[k + 1], d.depth, kCoreShift,
                                k < 2 ? 0.035 : 0.02});
      if (k > 0) {
        // Knuckle over the pip or dip joint, on the back of the finger.
        Frame f = segment_frame(d, k);
        const double r = d.radius[k];
        const double top = (d.depth + kCoreShift) * r;  // the back of the finger's core
        f.origin = f.origin + f.v * (top + 0.06 - 0.4 * r);
        parts.pads.push_back({f, {0.6 * r, 0.4 * r, 0.45 * r}});
      }
      if (k == 2) {
        // Nail: a thin plate on the back of the distal phalanx, raised a little.
        Frame f = segment_frame(d, k);
        const double r = d.radius[3], reach = length + r;
        f.origin = f.origin + f.w * (0.5 * reach) + f.v * (d.depth * r * 0.86);
        parts.nails.push_back({f, {0.66 * r, 0.2 * r, 0.4 * reach}});
      }
      if (k == 0 && !pad_on_first) continue;
      const double r = 0.5 * (d.radius[k] + d.radius[k + 1]);
      Frame f = segment_frame(d, k);
      if (k < 2) {
        f.origin = f.origin + f.w * (0.5 * length) - f.v * (0.38 * r);
        parts.pads.push_back({f, {0.78 * r, 0.52 * r, 0.42 * length}});
      } else {
        const double reach = length + d.radius[3];
        f.origin = f.origin + f.w * (0.5 * reach) - f.v * (0.36 * r);
        parts.pads.push_back({f, {0.8 * r, 0.58 * r, 0.5 * reach}});
      }
    }
    bound_digit(parts, d);
    return parts;
  };
  for (int i = 0; i < 4; ++i) fingers_.push_back(make_digit(layout.digits[i + 1], true));
  thumb_ = make_digit(thumb, false);
}

double HandShape::palm_top(double x) const {
  // Through the knuckles, extended flat beyond the outer two.
  if (x <= knuckle_x_[0]) return knuckle_y_[0];
  for (int i = 0; i < 3; ++i)
    if (x <= knuckle_x_[i + 1]) {
      const double t = (x - knuckle_x_[i]) / (knuckle_x_[i + 1] - knuckle_x_[i]);
      return knuckle_y_[i] + (knuckle_y_[i + 1] - knuckle_y_[i]) * implicit::smoothstep(0, 1, t);
    }
  return knuckle_y_[3];
}

double HandShape::palm_body(const glm::dvec3& p) const {
  const PalmSection s = palm_section(p.y);
  const double half_depth = 0.5 * (s.back + s.front);
  const double center_z = 0.5 * (s.back - s.front);
  const double rc = std::min(0.95 * half_depth, s.half_width);
  const double x = p.x - s.center_x, z = p.z - center_z;
  // A rounded rectangle across the palm, turning into an ellipse towards the wrist.
  const double roundness = 1 - implicit::smoothstep(1.0, 4.0, p.y);
  const double section = (1 - roundness) * implicit::rounded_rectangle(x, z, s.half_width, half_depth, rc) +
                         roundness * implicit::ellipse(x, z, s.half_width, half_depth);
  // Rounded distal end just beyond the line of the knuckles; the forearm's stump ends at y = -2.
  const double rr = 0.8;
  const double end = std::max(p.y - (palm_top(p.x) + 0.25), -2.0 - p.y);
  const double a = section + rr, b = end + rr;
  return std::min(std::max(a, b), 0.0) + std::hypot(std::max(a, 0.0), std::max(b, 0.0)) - rr;
}

double HandShape::palm(const glm::dvec3& p) const {
  double d = palm_body(p);
  for (const PalmPart& part : palm_parts_)
    if (part.blob.lower_bound(p) < d + part.blend) d = smooth_min(d, part.blob.value(p), part.blend);
  for (const Tendon& tendon : tendons_)
    if (tendon.segment.lower_bound(p) < d + tendon.blend)
      d = smooth_min(d, tendon.segment.value(p), tendon.blend);
  return d;
}

double HandShape::digit(const DigitParts& parts, const glm::dvec3& p) {
  // Parts that cannot change the value (their lower bound is beyond the blend) are skipped.
  double d = parts.segments[0].value(p);
  for (std::size_t k = 1; k < parts.segments.size(); ++k)
    if (parts.segments[k].lower_bound(p) < d + kSegmentBlend)
      d = smooth_min(d, parts.segments[k].value(p), kSegmentBlend);
  for (const Blob& pad : parts.pads)
    if (pad.lower_bound(p) < d + kPadBlend) d = smooth_min(d, pad.value(p), kPadBlend);
  for (const Blob& nail : parts.nails)
    if (nail.lower_bound(p) < d + kNailBlend) d = smooth_min(d, nail.value(p), kNailBlend);
  return d;
}

double HandShape::operator()(const glm::dvec3& p) const {
  // Fingers blend with one another (a narrow fillet where they meet at the webs) and with the
  // palm; the thumb with both. Parts are skipped only where their lower bound shows they cannot
  // change the result: smooth_min(a, b, k) = a when b >= a + k.
  constexpr double between_fingers = 0.45, finger_blend = 0.7, thumb_blend = 0.9;
  const double palm_value = palm(p);
  std::array<double, 4> bounds{};
  for (std::size_t i = 0; i < fingers_.size(); ++i) bounds[i] = fingers_[i].lower_bound(p);
  double hand = palm_value;
  // The three blends between the fingers lower their minimum by at most 3/4 of their radius.
  if (*std::min_element(bounds.begin(), bounds.end()) - 0.75 * between_fingers < palm_value + finger_blend) {
    double fingers = INFINITY;
    for (std::size_t i = 0; i < fingers_.size(); ++i)
      if (bounds[i] < fingers + between_fingers) fingers = smooth_min(fingers, digit(fingers_[i], p), between_fingers);
    hand = smooth_min(palm_value, fingers, finger_blend);
  }
  if (thumb_.lower_bound(p) >= hand + thumb_blend) return hand;
  return smooth_min(hand, digit(thumb_, p), thumb_blend);
}

glm::dvec3 HandShape::gradient(const glm::dvec3& p) const {
  constexpr double h = 1e-5;
  const auto& f = *this;
  return glm::dvec3{f(p + glm::dvec3{h, 0, 0}) - f(p - glm::dvec3{h, 0, 0}), f(p + glm::dvec3{0, h, 0}) - f(p - glm::dvec3{0, h, 0}),
              f(p + glm::dvec3{0, 0, h}) - f(p - glm::dvec3{0, 0, h})} *
         (1.0 / (2 * h));
}

}  // namespace handrig::hand_detail
