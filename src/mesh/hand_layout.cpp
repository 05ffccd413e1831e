#include "mesh/hand_layout.h"

#include <cmath>

#include "mesh/implicit_primitives.h"

namespace handrig::hand_detail {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;

/// A finger as measured on an adult hand: its knuckle, the fan angle of its direction in the
/// palm's plane (degrees, positive towards +x), the relaxed flexion of its three joints
/// (degrees), its three segment lengths (mcp-pip, pip-dip, dip-skin tip, cm) and its half-widths
/// at the mcp, pip, dip and tip.
struct FingerSpec {
  const char* name;
  glm::dvec3 cmc, mcp;
  double fan_deg;
  std::array<double, 3> rest_flex_deg;
  std::array<double, 3> length;
  std::array<double, 4> radius;
  double depth;
};

Digit make_finger(const FingerSpec& s) {
  Digit d;
  d.name = s.name;
  d.cmc = s.cmc;
  d.radius = s.radius;
  d.depth = s.depth;
  const glm::dvec3 along0{std::sin(s.fan_deg * kDegree), std::cos(s.fan_deg * kDegree), 0};
  const glm::dvec3 palmar0{0, 0, -1};
  d.chain[0] = s.mcp;
  double flex = 0;
  for (int k = 0; k < 3; ++k) {
    flex += s.rest_flex_deg[k] * kDegree;
    d.along[k] = along0 * std::cos(flex) + palmar0 * std::sin(flex);
    d.palmar[k] = palmar0 * std::cos(flex) - along0 * std::sin(flex);
    const double length = k < 2 ? s.length[k] : s.length[k] - s.radius[3];
    d.chain[k + 1] = d.chain[k] + d.along[k] * length;
  }
  return d;
}

/// The thumb: metacarpal from the cmc along `metacarpal_dir`, then two phalanges whose plane of
/// flexion contains `phalanx_dir`; `pad_side` is the direction its pad faces (towards the palm
/// and the index), made perpendicular to each segment.
Digit make_thumb() {
  Digit d;
  d.name = "thumb";
  d.cmc = {-1.75, 2.0, -0.55};
  d.radius = {1.3, 1.15, 1.06, 0.94};
  d.depth = 0.86;
  const std::array<double, 3> length{4.4, 3.1, 2.75};
  const std::array<double, 3> rest_flex_deg{0, 6, 12};
  const glm::dvec3 metacarpal_dir = glm::normalize(glm::dvec3{-0.55, 0.80, -0.22});
  const glm::dvec3 phalanx_dir = glm::normalize(glm::dvec3{-0.33, 0.93, -0.12});
  const glm::dvec3 pad_side = glm::normalize(glm::dvec3{0.82, 0.0, -0.57});
  d.chain[0] = d.cmc;
  d.along[0] = metacarpal_dir;
  d.palmar[0] = glm::normalize(pad_side - metacarpal_dir * glm::dot(pad_side, metacarpal_dir));
  const glm::dvec3 along1 = phalanx_dir;
  const glm::dvec3 palmar1 = glm::normalize(pad_side - along1 * glm::dot(pad_side, along1));
  double flex = 0;
  for (int k = 0; k < 3; ++k) {
    if (k > 0) {
      flex += rest_flex_deg[k] * kDegree;
      d.along[k] = along1 * std::cos(flex) + palmar1 * std::sin(flex);
      d.palmar[k] = palmar1 * std::cos(flex) - along1 * std::sin(flex);
    }
    const double len = k < 2 ? length[k] : length[k] - d.radius[3];
    d.chain[k + 1] = d.chain[k] + d.along[k] * len;
  }
  return d;
}

}  // namespace

HandLayout default_hand_layout() {
  HandLayout h;
  h.wrist = {0.1, 1.0, -0.1};
  h.digits[0] = make_thumb();
  const FingerSpec fingers[4] = {
      {"index", {-1.5, 3.0, -0.1}, {-2.85, 9.05, -0.15}, -5, {2, 6, 5}, {4.05, 2.35, 2.15},
       {1.0, 0.92, 0.84, 0.78}, 0.88},
      {"middle", {-0.35, 3.1, -0.1}, {-0.75, 9.4, -0.05}, -1, {2, 6, 5}, {4.5, 2.8, 2.3},
       {1.03, 0.94, 0.86, 0.8}, 0.88},
      {"ring", {0.75, 2.9, -0.1}, {1.2, 9.1, -0.15}, 4, {2, 6, 5}, {4.2, 2.6, 2.2},
       {0.97, 0.89, 0.81, 0.75}, 0.88},
      {"pinky", {1.85, 2.6, -0.15}, {3.1, 8.3, -0.3}, 9.5, {2, 6, 5}, {3.35, 1.95, 1.95},
       {0.86, 0.78, 0.71, 0.66}, 0.88},
  };
  for (int i = 0; i < 4; ++i) h.digits[i + 1] = make_finger(fingers[i]);
  return h;
}

}  // namespace handrig::hand_detail
