#include "rig/hand_skeleton.h"

#include <stdexcept>

namespace handrig {

Skeleton hand_skeleton(const std::vector<HandJoint>& hand) {
  std::vector<Joint> joints;
  for (const HandJoint& h : hand) {
    Joint j{h.name, -1, h.center, {}};
    if (!h.parent.empty()) {
      for (std::size_t k = 0; k < joints.size(); ++k)
        if (joints[k].name == h.parent) j.parent = static_cast<int>(k);
      if (j.parent < 0) throw std::invalid_argument("hand_skeleton: " + h.name + "'s parent " + h.parent + " comes later");
    }
    for (const HandDof& d : h.dofs) j.dofs.push_back({d.name, glm::normalize(d.axis), d.min_deg, d.max_deg});
    joints.push_back(std::move(j));
  }
  return Skeleton(std::move(joints));
}

}  // namespace handrig
