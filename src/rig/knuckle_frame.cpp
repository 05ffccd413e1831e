#include "rig/knuckle_frame.h"

#include "rig/rigid.h"

namespace handrig {

KnuckleFrame knuckle_frame(const std::map<std::string, glm::dvec3>& c, bool left) {
  KnuckleFrame f;
  f.along = glm::normalize(c.at("middle_mcp") - c.at("wrist"));
  const glm::dvec3 across = c.at("pinky_mcp") - c.at("index_mcp");
  f.across = glm::normalize(across - f.along * glm::dot(across, f.along));
  f.back = left ? glm::cross(f.along, f.across) : glm::cross(f.across, f.along);
  return f;
}

bool left_from_geometry(const std::map<std::string, glm::dvec3>& c) {
  const KnuckleFrame right = knuckle_frame(c, false);
  const glm::dvec3 base = (c.at("index_mcp") + c.at("pinky_mcp") + c.at("wrist")) / 3.0;
  double behind = 0;  // along a right hand's back: negative is a right hand's palm side
  for (const char* name : {"thumb_mcp", "thumb_ip", "index_dip", "middle_dip", "ring_dip", "pinky_dip"})
    behind += glm::dot(c.at(name) - base, right.back);
  return behind > 0;
}

}  // namespace handrig
