#pragma once
// A hand's frame from its joint centres (default names, DESIGN.md §3), and its side.
#include <map>
#include <string>

#include <glm/glm.hpp>

namespace handrig {

/// The frame at the knuckles: `along` (wrist -> middle MCP), `across` (index MCP -> pinky MCP, away
/// from the thumb, square to along), `back` (out of the back of the hand: across x along for a
/// right hand, along x across for a left one). Needs wrist, index_mcp, middle_mcp, pinky_mcp.
struct KnuckleFrame {
  glm::dvec3 along, across, back;
};
KnuckleFrame knuckle_frame(const std::map<std::string, glm::dvec3>& centres, bool left);

/// Left or right from the joints alone: the thumb and the finger ends lie on the palm's side of
/// the knuckles, so a hand whose thumb MCP and IP and finger DIPs lie, summed, behind a right
/// hand's back is a left hand. Needs those joints too.
bool left_from_geometry(const std::map<std::string, glm::dvec3>& centres);

}  // namespace handrig
