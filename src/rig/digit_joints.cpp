#include "rig/digit_joints.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "rig/digit_profile.h"
#include "rig/rigid.h"

namespace handrig {
namespace {

constexpr const char* kChains[5][3] = {{"thumb_cmc", "thumb_mcp", "thumb_ip"},
                                       {"index_mcp", "index_pip", "index_dip"},
                                       {"middle_mcp", "middle_pip", "middle_dip"},
                                       {"ring_mcp", "ring_pip", "ring_dip"},
                                       {"pinky_mcp", "pinky_pip", "pinky_dip"}};

/// A joint's window around its default place, as a share of its bone's length.
constexpr double kWindow = 0.4;
/// The least knuckle a profile must show, as a share of the digit's width: the skin's thickness
/// through the digit at the joint above the mean of its thickness a fifth of the width to either
/// side. (On the family's 1,200-vertex hands the knuckles show 0.03 to 0.06, a phalanx's pads at
/// most 0.02.)
constexpr double kLeastKnuckle = 0.025;
/// The least bulge of the thumb's free side over its MCP (free_side_knuckle), as a share of the
/// thumb's width: on the family's 1,200-vertex hands it bulges 0.021 (a rounder thumb than the
/// bundled one) to 0.056 (a flatter one), a finger's pads at most 0.02 (kLeastKnuckle).
constexpr double kLeastFreeBulge = 0.02;
/// How far to either side of a cut the back's knuckle is measured against, as a share of the
/// digit's width.
constexpr double kBackReach = 0.2;
/// How far below the peak of the back over a metacarpal's head its crest ends towards the tip, as a
/// share of the digit's width (back_knuckle).
constexpr double kCrest = 0.01;
/// How far a finger's PIP and DIP lie from the cuts' middle towards the palm, as a share of the
/// finger's thickness there (back to palm side): the default skeleton's joints do not lie midway
/// through the finger. Measured on the bundled hand with its skeleton (cuts along the true
/// joints): 0.060 to 0.069 at 1,200 and at 26,000 vertices (a test keeps it in step).
constexpr double kJointDepth = 0.064;

glm::dmat3 rotation_onto(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 axis = glm::cross(a, b);
  const double s = glm::length(axis), c = glm::dot(a, b);
  if (s < 1e-12) return glm::dmat3(1.0);
  return axis_rotation(axis * (1.0 / s), std::atan2(s, c) * 180 / std::numbers::pi);
}

/// The profile read: per cut, how far its thickness stands above its neighbours' (the knuckle).
struct Reading {
  std::vector<DigitSection> cuts;
  std::vector<double> knuckle;  // per cut, share of the width; -inf where not measured
  double width = 0, step = 0;

  /// The centre of the digit's middle at arc length s (between cuts), clamped to the cuts.
  glm::dvec3 centre(double s) const {
    const double k = std::clamp(s / step - 1, 0.0, static_cast<double>(cuts.size() - 1));
    const std::size_t i = std::min(static_cast<std::size_t>(k), cuts.size() - 1), j = std::min(i + 1, cuts.size() - 1);
    return cuts[i].centre + (cuts[j].centre - cuts[i].centre) * (k - static_cast<double>(i));
  }

  /// Where a finger's joint lies in the cut at arc length s: the middle moved kJointDepth of the
  /// finger's thickness there towards the palm (when both rays meet the finger's skin).
  glm::dvec3 joint_at(double s) const {
    const glm::dvec3 middle = centre(s);
    const std::size_t i = std::min(static_cast<std::size_t>(std::max(0.0, std::round(s / step - 1))), cuts.size() - 1);
    const DigitSection& c = cuts[i];
    if (!(c.dorsal > 0) || !(c.palmar > 0) || c.dorsal + c.palmar > 3 * width) return middle;
    return middle - c.back * (kJointDepth * (c.dorsal + c.palmar));
  }

  /// The arc length of the cut whose centre is nearest to `p`.
  double nearest(const glm::dvec3& p) const {
    double best = INFINITY, s = 0;
    for (const DigitSection& c : cuts)
      if (const double d = glm::distance(c.centre, p); d < best) best = d, s = c.s;
    return s;
  }

  /// The first arc length beyond `from` where the middle line comes within `distance` of `p`
  /// (coming from the tip), refined between the cuts; none when it does not.
  std::optional<double> at_distance(const glm::dvec3& p, double distance, double from) const {
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      if (cuts[i].s < from) continue;
      const double a = glm::distance(cuts[i].centre, p) - distance, b = glm::distance(cuts[i + 1].centre, p) - distance;
      if (a > 0 && b <= 0) return cuts[i].s + (cuts[i + 1].s - cuts[i].s) * a / (a - b);
    }
    return std::nullopt;
  }

  /// The strongest knuckle within [lo, hi] of arc length, if one stands out; its place refined
  /// between the cuts by a parabola through the three best.
  std::optional<double> knuckle_in(double lo, double hi) const {
    std::optional<std::size_t> best;
    for (std::size_t i = 1; i + 1 < cuts.size(); ++i) {
      if (cuts[i].s < lo || cuts[i].s > hi) continue;
      if (knuckle[i] < kLeastKnuckle || knuckle[i] < knuckle[i - 1] || knuckle[i] < knuckle[i + 1]) continue;
      if (!best || knuckle[i] > knuckle[*best]) best = i;
    }
    if (!best) return std::nullopt;
    const double a = knuckle[*best - 1], b = knuckle[*best], c = knuckle[*best + 1];
    const double curvature = a - 2 * b + c;
    const double shift = curvature < 0 ? std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5) : 0.0;
    return cuts[*best].s + shift * step;
  }
};

/// The thumb's MCP from its free side, where the cuts through the thumb alone show no knuckle
/// (it sits at the first web, past which a cut's thickness is the palm's): the web reaches one
/// side across the thumb only, and the other, free side still bulges over the joint's head. The
/// strongest bulge of the free side's distance from the middle line within [lo, hi] of arc length
/// in the cuts past the web (standing at least kLeastFreeBulge of the width above the mean of the
/// distances a fifth of the width to either side; the free side is the one nearer the middle line
/// over those cuts), refined between the cuts by a parabola. The joint lies in that cut, centred
/// between the back and the palm side, as deep under the free side's skin as the mean of the
/// thumb's half-thickness there and its half-width through the thumb alone (the median width of
/// the cuts before the web). On the family's 1,200-vertex hands with the bundled thumb's shape the
/// free side bulges 0.036 to 0.052 of the width there, about 0.4% of the hand's length before the
/// true MCP; the depth puts the joint within 0.8% of the hand's length of it. That depth was
/// chosen on those hands; it holds on thumbs of other shapes (the family's
/// flatter thumb, 1.2 times as wide and 0.85 times as thick, and its rounder one, 0.85 times as
/// wide and 1.15 times as thick: 0.65% and 0.83%), where either half alone (a round thumb, as deep
/// under its side as under its back: the half-thickness; or the half-width before the web) puts
/// the joint 1.0% to 1.4% of the hand's length off, across the thumb one way or the other.
/// None when no such bulge stands out.
std::optional<glm::dvec3> free_side_knuckle(const Reading& r, double lo, double hi) {
  const std::vector<DigitSection>& cuts = r.cuts;
  const std::size_t n = cuts.size();
  std::size_t end = 0;
  while (end < n && !cuts[end].in_digit) ++end;
  while (end < n && cuts[end].in_digit) ++end;
  if (end >= n) return std::nullopt;
  const auto distance = [&](std::size_t i, bool right) {
    const double d = right ? cuts[i].right : cuts[i].left;
    return d > 0 ? d : INFINITY;
  };
  double far_left = 0, far_right = 0;
  for (std::size_t i = end; i < n && cuts[i].s <= hi; ++i) {
    far_left = std::max(far_left, distance(i, false));
    far_right = std::max(far_right, distance(i, true));
  }
  if (!(far_left > 0) || far_left == far_right) return std::nullopt;
  const bool right = far_right < far_left;
  const std::size_t h = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.2 * r.width / r.step)));
  std::optional<std::size_t> best;
  double strongest = kLeastFreeBulge;
  for (std::size_t i = std::max(end, h); i + h < n; ++i) {
    if (cuts[i].s < lo || cuts[i].s > hi) continue;
    const double f = distance(i, right);
    if (!std::isfinite(f) || f < distance(i - 1, right) || f < distance(i + 1, right)) continue;
    const double bulge = (f - 0.5 * (distance(i - h, right) + distance(i + h, right))) / r.width;
    if (bulge >= strongest) strongest = bulge, best = i;
  }
  if (!best) return std::nullopt;
  const DigitSection& c = cuts[*best];
  if (!(c.dorsal > 0) || !(c.palmar > 0)) return std::nullopt;
  const double a = distance(*best - 1, right), b = distance(*best, right), e = distance(*best + 1, right);
  const double curvature = a - 2 * b + e;
  const double shift = std::isfinite(curvature) && curvature < 0 ? std::clamp(0.5 * (a - e) / curvature, -0.5, 0.5) : 0.0;
  const glm::dvec3 across = glm::cross(c.back, c.along) * (right ? 1.0 : -1.0);
  const double depth = 0.25 * (c.dorsal + c.palmar + r.width);
  return c.origin + across * (b - depth) + c.back * (0.5 * (c.dorsal - c.palmar)) - c.along * (shift * r.step);
}

/// A finger's MCP from the knuckle on its back, in the cuts past its webs (where the cuts go on
/// straight along the proximal phalanx's line into the palm, on which the MCP lies): the head of
/// the metacarpal bulges the back of the hand, and the back's distance from the line peaks over
/// it. The peak (a cut whose distance is the greatest within `reach` of arc length to either
/// side) within [lo, hi] of arc length nearest to `prior`; but the back of the hand rises on
/// towards the wrist, which moves the peak of the head's bulge that way off the head (on the
/// family's hands the peak lies 0.3% to 2.5% of the hand's length nearer the wrist than the true
/// MCP). The joint lies under the distal end of the crest instead: from the peak towards the tip,
/// the last skin within kCrest of the digit's width of the peak's height (the head's top, where its
/// distal face falls away to the finger, which the slope behind does not move), refined between
/// the cuts; on the family's hands it lies 1.3% of the hand's length before to 1.5% behind the
/// true MCP along the finger, 0.1% before on average, but 2.1% before where the knuckle's top is
/// one flat facet of a coarse skin (the short fingers' middle finger). The joint lies in that cut, at the line's depth, across the
/// finger where `guess` (the palm fit's place) lies: the line's straight run into the palm drifts
/// sideways more than the palm's fit does. None when the back shows no peak there.
std::optional<glm::dvec3> back_knuckle(const Reading& r, double lo, double hi, double prior, double reach, const glm::dvec3& guess) {
  const std::vector<DigitSection>& cuts = r.cuts;
  const std::size_t n = cuts.size();
  std::size_t end = 0;
  while (end < n && !cuts[end].in_digit) ++end;
  while (end < n && cuts[end].in_digit) ++end;
  const std::size_t h = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(reach / r.step)));
  std::optional<std::size_t> best;
  for (std::size_t i = std::max(end, h); i + h < n; ++i) {
    if (cuts[i].s < lo || cuts[i].s > hi || !(cuts[i].dorsal > 0)) continue;
    bool peak = true;
    for (std::size_t j = i - h; j <= i + h && peak; ++j) peak = j == i || (cuts[j].dorsal > 0 && cuts[j].dorsal < cuts[i].dorsal);
    if (peak && (!best || std::abs(cuts[i].s - prior) < std::abs(cuts[*best].s - prior))) best = i;
  }
  if (!best) return std::nullopt;
  // The crest's distal end: the cuts towards the tip while the back stands within kCrest of the
  // width of the peak's height, refined to where it falls below that between two cuts.
  const double level = cuts[*best].dorsal - kCrest * r.width;
  std::size_t edge = *best;
  while (edge > end && cuts[edge - 1].dorsal >= level) --edge;
  double shift = 0;  // cuts towards the tip from `edge`
  if (edge > 0 && cuts[edge - 1].dorsal > 0 && cuts[edge - 1].dorsal < level)
    shift = (cuts[edge].dorsal - level) / (cuts[edge].dorsal - cuts[edge - 1].dorsal);
  const DigitSection& c = cuts[edge];
  const glm::dvec3 across = glm::cross(c.back, c.along);
  return c.origin + across * glm::dot(guess - c.origin, across) + c.along * (shift * r.step);
}

Reading read_profile(const Mesh& mesh, const DigitProbe& probe) {
  Reading r;
  r.cuts = digit_profile(mesh, probe);
  r.step = probe.step;
  std::vector<double> widths;
  for (const DigitSection& c : r.cuts)
    if (c.in_digit) widths.push_back(c.left + c.right);
  std::sort(widths.begin(), widths.end());
  r.width = widths.empty() ? 2 * probe.radius : widths[widths.size() / 2];
  const std::size_t n = r.cuts.size();
  std::vector<double> thickness(n, NAN), smooth(n, NAN);
  for (std::size_t i = 0; i < n; ++i)
    // A cut whose back or palm ray leaves the digit's skin and meets other skin farther off (as
    // digit_profile tells it: farther than three radii through) has no thickness of the digit's:
    // a thumb that lies against the palm steps there, which would read as a knuckle.
    if (r.cuts[i].dorsal > 0 && r.cuts[i].palmar > 0 && r.cuts[i].dorsal + r.cuts[i].palmar < 3 * probe.radius)
      thickness[i] = r.cuts[i].dorsal + r.cuts[i].palmar;
  for (std::size_t i = 1; i + 1 < n; ++i) smooth[i] = (thickness[i - 1] + thickness[i] + thickness[i + 1]) / 3;
  const std::size_t h = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.2 * r.width / r.step)));
  r.knuckle.assign(n, -INFINITY);
  for (std::size_t i = h; i + h < n; ++i) {
    // Only through the digit alone: beyond its webs a cut's thickness is the palm's.
    if (!r.cuts[i + h].in_digit) continue;
    const double k = (smooth[i] - 0.5 * (smooth[i - h] + smooth[i + h])) / r.width;
    if (std::isfinite(k)) r.knuckle[i] = k;
  }
  return r;
}

int index_of(const std::vector<HandJoint>& joints, const std::string& name) {
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return static_cast<int>(j);
  return -1;
}

/// A finger's flex axis at a joint whose bone runs along `bone`: the normal of the finger's plane
/// of flexion (`proximal` x palm side) made square to `bone`; the second DOF (the MCP's
/// abduction) re-squared to it, keeping its sense.
void finger_axes(HandJoint& joint, const glm::dvec3& proximal, const glm::dvec3& bone, const glm::dvec3& back) {
  const glm::dvec3 plane = glm::cross(proximal, -back);
  const glm::dvec3 axis = plane - bone * glm::dot(plane, bone);
  if (!(glm::length(axis) > 1e-9)) return;
  glm::dvec3 flex = glm::normalize(axis);
  if (glm::dot(flex, joint.dofs[0].axis) < 0) flex = -flex;  // keeps the default's sense
  joint.dofs[0].axis = flex;
  for (std::size_t k = 1; k < joint.dofs.size(); ++k) {
    const glm::dvec3 a = joint.dofs[k].axis - flex * glm::dot(joint.dofs[k].axis, flex);
    if (glm::length(a) > 1e-9) joint.dofs[k].axis = glm::normalize(a);
  }
}

DigitProbe probe_for(const std::vector<HandJoint>& joints, const int chain[3], const glm::dvec3& tip, const glm::dvec3& back, double length) {
  DigitProbe probe;
  probe.tip = tip;
  probe.inward = glm::normalize(joints[chain[2]].center - tip);
  probe.back = back;
  probe.radius = 0.05 * length;
  probe.step = 0.004 * length;
  return probe;
}

}  // namespace

std::array<std::optional<glm::dvec3>, 4> mcps_on_finger_lines(const Mesh& mesh, const std::vector<HandJoint>& joints,
                                                             const std::array<glm::dvec3, 5>& tips, const glm::dvec3& back, double length) {
  std::array<std::optional<glm::dvec3>, 4> out;
  for (int d = 1; d < 5; ++d) {
    int chain[3];
    for (int k = 0; k < 3; ++k) chain[k] = index_of(joints, kChains[d][k]);
    if (chain[0] < 0 || chain[1] < 0 || chain[2] < 0 || !(glm::distance(joints[chain[2]].center, tips[d]) > 0)) continue;
    const glm::dvec3 mcp = joints[chain[0]].center;
    DigitProbe probe = probe_for(joints, chain, tips[d], back, length);
    probe.reach = (glm::distance(tips[d], joints[chain[2]].center) + glm::distance(joints[chain[2]].center, joints[chain[1]].center) +
                   glm::distance(joints[chain[1]].center, mcp)) * (1 + kWindow);
    const std::vector<DigitSection> cuts = digit_profile(mesh, probe);
    double best = INFINITY;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const glm::dvec3 a = cuts[i].centre, b = cuts[i + 1].centre;
      const double t = glm::dot(b - a, b - a) > 0 ? std::clamp(glm::dot(mcp - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0) : 0.0;
      const glm::dvec3 p = a + (b - a) * t;
      if (const double dist = glm::distance(p, mcp); dist < best) best = dist, out[d - 1] = p;
    }
  }
  return out;
}

void place_digit_joints(const Mesh& mesh, std::vector<HandJoint>& joints, const std::array<glm::dvec3, 5>& tips, const glm::dvec3& back,
                        double length, std::vector<std::string>& notes) {
  std::array<std::optional<glm::dvec3>, 5> ends;     // per digit, its end on the middle line, once read
  std::array<std::optional<double>, 5> shifts;       // per finger, how far its MCP moved to the back's knuckle
  for (int d = 0; d < 5; ++d) {
    int chain[3];
    for (int k = 0; k < 3; ++k) chain[k] = index_of(joints, kChains[d][k]);
    if (chain[0] < 0 || chain[1] < 0 || chain[2] < 0) continue;
    const glm::dvec3 old_base = joints[chain[0]].center, middle = joints[chain[1]].center, last = joints[chain[2]].center;
    const double distal = glm::distance(tips[d], last), mid = glm::distance(last, middle), proximal = glm::distance(middle, old_base);
    if (!(distal > 0) || !(mid > 0) || !(proximal > 0)) continue;
    DigitProbe probe = probe_for(joints, chain, tips[d], back, length);
    probe.reach = (distal + mid + proximal) * (1 + kWindow);
    const Reading profile = read_profile(mesh, probe);
    if (profile.cuts.size() < 8) {
      notes.push_back(std::string(kChains[d][2]) + ", " + kChains[d][1] + ": the skin has no cross-sections there; kept at the default proportions");
      continue;
    }
    // A joint's knuckle is sought around the default proportions' place from the joint found
    // before it; without one, the joint keeps the default's place, taken onto the middle line.
    const auto found = [&](int k, double prior, double bone) {
      const std::optional<double> s = profile.knuckle_in(std::max(prior - kWindow * bone, 0.5 * profile.width), prior + kWindow * bone);
      if (s) return *s;
      notes.push_back(std::string(kChains[d][k]) + ": no clear knuckle in the skin's profile; placed at the default proportions");
      return profile.nearest(joints[chain[k]].center);
    };
    const double s_last = found(2, distal, distal);
    double s_middle = profile.knuckle_in(s_last + (1 - kWindow) * mid, s_last + (1 + kWindow) * mid).value_or(-1);
    std::optional<glm::dvec3> kept_middle;
    if (s_middle < 0 && d == 0) {
      kept_middle = free_side_knuckle(profile, s_last + (1 - kWindow) * mid, s_last + (1 + kWindow) * mid);
      if (kept_middle) s_middle = profile.nearest(*kept_middle);
    }
    if (s_middle < 0) {
      // No knuckle (the thumb's MCP, often): the middle line where the default's place lies
      // within the digit's half-width of it, else where the middle line comes within the
      // default's bone length of the base.
      const double s_near = profile.nearest(middle);
      if (glm::distance(profile.centre(s_near), middle) < 0.5 * profile.width) {
        kept_middle = profile.centre(s_near);
        s_middle = s_near;
        notes.push_back(std::string(kChains[d][1]) + ": no clear knuckle in the skin's profile; placed at the default proportions");
      } else {
        s_middle = profile.at_distance(old_base, proximal, s_last).value_or(s_near);
        notes.push_back(std::string(kChains[d][1]) + ": no clear knuckle in the skin's profile; placed at the default length from " +
                        kChains[d][0]);
      }
    }
    const glm::dvec3 new_last = d > 0 ? profile.joint_at(s_last) : profile.centre(s_last);
    const glm::dvec3 new_middle = kept_middle.value_or(d > 0 ? profile.joint_at(s_middle) : profile.centre(s_middle));
    // The digit's end on its middle line: where the distal bone is aimed.
    ends[d] = profile.centre(std::min(0.5 * profile.width, 0.5 * s_last));
    joints[chain[1]].center = new_middle;
    joints[chain[2]].center = new_last;
    if (d > 0) {
      // The MCP moves along the finger's proximal bone to the knuckle on the back.
      const glm::dvec3 way = glm::normalize(new_middle - old_base);
      std::optional<glm::dvec3> mcp = back_knuckle(profile, s_middle + (1 - kWindow) * proximal, s_middle + (1 + kWindow) * proximal,
                                                   s_middle + proximal, kBackReach * profile.width, old_base);
      if (!mcp) {
        // The finger's line may run aslant into the palm, past the side of its knuckle (the little
        // finger's, often): the back's crest looked for on the straight line from the PIP found to
        // where the palm's fit put the MCP.
        DigitProbe line = probe;
        line.tip = new_middle;
        line.inward = glm::normalize(old_base - new_middle);
        line.straight = true;
        line.reach = proximal * (1 + kWindow) + kBackReach * profile.width;
        Reading straight = read_profile(mesh, line);
        straight.width = profile.width;
        if (straight.cuts.size() >= 8)
          if ((mcp = back_knuckle(straight, (1 - kWindow) * proximal, (1 + kWindow) * proximal, proximal, kBackReach * profile.width, old_base)))
            notes.push_back(std::string(kChains[d][0]) + ": the knuckle on the back of the hand found on the line from " + kChains[d][1] +
                            " to the palm's fit, not on the finger's line");
      }
      if (mcp) {
        shifts[d] = glm::dot(*mcp - old_base, way);
        joints[chain[0]].center = *mcp;
      }
      continue;
    }
    // The thumb bends across the palm, not in a plane square to it: its MCP's and IP's axes turn
    // with its distal bone (the best found: from the IP's knuckle to the tip).
    const glm::dvec3 before = tips[d] - last, after = *ends[d] - new_last;
    if (!(glm::length(before) > 0) || !(glm::length(after) > 0)) continue;
    const glm::dmat3 turn = rotation_onto(glm::normalize(before), glm::normalize(after));
    for (int k = 1; k < 3; ++k)
      for (HandDof& dof : joints[chain[k]].dofs) dof.axis = glm::normalize(turn * dof.axis);
  }
  // A finger whose back shows no knuckle (the little finger's line runs aslant into the palm,
  // under a back that rises all the way) moves its MCP along its proximal bone as far as its
  // nearest neighbour's found knuckle moved that one's: the knuckles lie on one arc across the
  // palm. (On the family's hands whose little finger shows none, its MCP so moved lies 0.3% to
  // 1.2% of the hand's length from the true one.)
  for (int d = 1; d < 5; ++d) {
    if (shifts[d] || !ends[d]) continue;
    std::optional<double> shift;
    for (int gap = 1; gap < 4 && !shift; ++gap)
      for (const int n : {d + gap, d - gap})
        if (n >= 1 && n < 5 && shifts[n] && !shift) shift = shifts[n];
    const int mcp = index_of(joints, kChains[d][0]), pip = index_of(joints, kChains[d][1]);
    if (!shift) {
      notes.push_back(std::string(kChains[d][0]) + ": no clear knuckle on the back of the hand; kept where the palm's fit put it");
      continue;
    }
    notes.push_back(std::string(kChains[d][0]) + ": no clear knuckle on the back of the hand; moved as its neighbour's");
    joints[mcp].center += glm::normalize(joints[pip].center - joints[mcp].center) * *shift;
  }
  // A finger flexes in the plane of its proximal bone and the palm's normal: its three flex axes
  // are that plane's normal (from the proximal bone, which lies near the palm's plane even when
  // the finger curls), made square to each bone.
  for (int d = 1; d < 5; ++d) {
    if (!ends[d]) continue;
    int chain[3];
    for (int k = 0; k < 3; ++k) chain[k] = index_of(joints, kChains[d][k]);
    const glm::dvec3 bones[3] = {joints[chain[1]].center - joints[chain[0]].center, joints[chain[2]].center - joints[chain[1]].center,
                                 *ends[d] - joints[chain[2]].center};
    if (!(glm::length(bones[0]) > 0)) continue;
    for (int k = 0; k < 3; ++k)
      if (glm::length(bones[k]) > 0) finger_axes(joints[chain[k]], glm::normalize(bones[0]), glm::normalize(bones[k]), back);
  }
}

}  // namespace handrig
