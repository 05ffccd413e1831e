#pragma once
// The default procedural hand, generated once per test process and shared by its tests.
#include <map>
#include <string>

#include "mesh/hand_generator.h"

namespace handrig::testing {

inline const Hand& default_hand() {
  static const Hand hand = make_hand();
  return hand;
}

/// The joints of `hand` by name.
inline std::map<std::string, HandJoint> joints_by_name(const Hand& hand) {
  std::map<std::string, HandJoint> out;
  for (const HandJoint& j : hand.joints) out[j.name] = j;
  return out;
}

}  // namespace handrig::testing
