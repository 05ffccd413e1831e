// The default skeleton of the procedural hand, placed from its layout (hand_layout.h).
#include "mesh/hand_generator.h"
#include "mesh/hand_layout.h"
#include "mesh/implicit_primitives.h"

namespace handrig {
namespace {

using hand_detail::Digit;

HandDof flex(const glm::dvec3& axis, double min_deg, double max_deg) { return {"flex", glm::normalize(axis), min_deg, max_deg}; }
HandDof abduct(const glm::dvec3& axis, double min_deg, double max_deg) {
  return {"abduct", glm::normalize(axis), min_deg, max_deg};
}

/// Flex axis of a metacarpal in the palm's arch: across the bone, positive towards the palm.
glm::dvec3 metacarpal_flex_axis(const Digit& d) {
  const glm::dvec3 bone = glm::normalize(d.chain[0] - d.cmc);
  const glm::dvec3 palm{0, 0, -1};
  return glm::cross(bone, palm - bone * glm::dot(palm, bone));
}

}  // namespace

std::vector<HandJoint> default_hand_joints() {
  const hand_detail::HandLayout layout = hand_detail::default_hand_layout();
  std::vector<HandJoint> joints;
  joints.push_back({"wrist", "", layout.wrist, {flex({-1, 0, 0}, -70, 80), {"deviation", {0, 0, -1}, -20, 30}}});

  const double cmc_flex_max[4] = {5, 8, 14, 20};
  for (int i = 0; i < 4; ++i) {
    const Digit& d = layout.digits[i + 1];
    const std::string cmc = d.name + "_cmc", mcp = d.name + "_mcp", pip = d.name + "_pip";
    // Spreading away from the middle finger: the index (and the middle finger itself) towards
    // the thumb, the ring and little fingers towards +x.
    const glm::dvec3 abduct_axis = i < 2 ? -d.palmar[0] : d.palmar[0];
    joints.push_back({cmc, "wrist", d.cmc, {flex(metacarpal_flex_axis(d), 0, cmc_flex_max[i])}});
    joints.push_back({mcp, cmc, d.chain[0], {flex(d.flex_axis(0), -20, 90), abduct(abduct_axis, -20, 20)}});
    joints.push_back({pip, mcp, d.chain[1], {flex(d.flex_axis(1), 0, 110)}});
    joints.push_back({d.name + "_dip", pip, d.chain[2], {flex(d.flex_axis(2), -10, 80)}});
  }

  const Digit& t = layout.thumb();
  // Abduction turns the metacarpal about the pad's direction, moving its tip along the flex
  // axis: away from the palm and the index.
  joints.push_back({"thumb_cmc", "wrist", t.chain[0], {flex(t.flex_axis(0), -20, 50), abduct(-t.palmar[0], 0, 60)}});
  joints.push_back({"thumb_mcp", "thumb_cmc", t.chain[1], {flex(t.flex_axis(1), -10, 60)}});
  joints.push_back({"thumb_ip", "thumb_mcp", t.chain[2], {flex(t.flex_axis(2), -15, 80)}});
  return joints;
}

}  // namespace handrig
