#include "rig/hand_checks.h"

#include <algorithm>
#include <map>
#include <set>
#include <cstdint>
#include <vector>

#include <tbb/parallel_sort.h>

#include "mesh/hand_generator.h"
#include "mesh/mesh_queries.h"
#include "mesh/vertex_weld.h"
#include "rig/knuckle_frame.h"
#include "rig/rigid.h"

namespace handrig {
namespace {

/// The next joint along a digit, for a joint's bone direction; "" for a last joint.
std::string next_along(const std::string& name) {
  static const std::map<std::string, std::string> kNext{
      {"wrist", "middle_mcp"},      {"thumb_cmc", "thumb_mcp"},   {"thumb_mcp", "thumb_ip"},
      {"index_cmc", "index_mcp"},   {"index_mcp", "index_pip"},   {"index_pip", "index_dip"},
      {"middle_cmc", "middle_mcp"}, {"middle_mcp", "middle_pip"}, {"middle_pip", "middle_dip"},
      {"ring_cmc", "ring_mcp"},     {"ring_mcp", "ring_pip"},     {"ring_pip", "ring_dip"},
      {"pinky_cmc", "pinky_mcp"},   {"pinky_mcp", "pinky_pip"},   {"pinky_pip", "pinky_dip"}};
  const auto it = kNext.find(name);
  return it == kNext.end() ? "" : it->second;
}

}  // namespace

HandFindings check_hand_skeleton(const Skeleton& skeleton, bool left) {
  HandFindings out;
  std::set<std::string> defaults;
  for (const HandJoint& j : default_hand_joints()) {
    defaults.insert(j.name);
    if (!skeleton.find(j.name)) out.errors.push_back("joint " + j.name + ": missing (the rig needs the default hand's joints)");
  }
  std::map<std::string, glm::dvec3> centres;
  for (const Joint& j : skeleton.joints()) {
    centres[j.name] = j.center;
    if (!defaults.count(j.name)) out.notes.push_back("joint " + j.name + ": not a joint of the default hand; nothing is rigged for it");
    for (const Dof& d : j.dofs)
      if (d.name != "flex" && d.name != "abduct" && d.name != "deviation")
        out.errors.push_back("joint " + j.name + ": DOF \"" + d.name + "\" is none of flex, abduct, deviation");
  }
  if (!out.errors.empty()) return out;

  const KnuckleFrame frame = knuckle_frame(centres, left);
  const glm::dvec3 palmar = -frame.back;
  for (const Joint& j : skeleton.joints()) {
    const std::optional<int> flex = skeleton.find_dof(*skeleton.find(j.name), "flex");
    if (!flex || (j.name.ends_with("_cmc") && !j.name.starts_with("thumb"))) continue;  // metacarpals: the palm's arch
    const std::string next = next_along(j.name);
    glm::dvec3 bone;
    if (!next.empty()) {
      bone = centres.at(next) - j.center;
    } else if (j.parent >= 0) {
      bone = j.center - skeleton.joint(j.parent).center;
    } else {
      continue;
    }
    if (glm::length(bone) == 0) continue;
    const glm::dvec3 motion = glm::cross(j.dofs[*flex].axis, glm::normalize(bone));
    // The thumb flexes across the palm, towards the little finger, as much as into it.
    const glm::dvec3 towards = j.name.starts_with("thumb") ? palmar + frame.across : palmar;
    if (glm::dot(motion, towards) < 0)
      out.errors.push_back("joint " + j.name + ": its flex axis would bend the " + (j.name == "wrist" ? "hand" : "digit") +
                           " backwards (a positive flex must curl towards the palm; reverse the axis)");
  }
  return out;
}

HandFindings check_hand_skin(const Mesh& mesh, const Skeleton& skeleton) {
  HandFindings out;
  const VertexWeld weld = weld_equal_positions(mesh.positions);
  if (!weld.identity())
    out.notes.push_back("mesh: " + std::to_string(weld.copies()) + " seam copies welded onto " + std::to_string(weld.first.size()) +
                        " places (exactly equal positions); each moves with its place");
  const Mesh welded = welded_mesh(mesh, weld);
  // Each triangle side as (lower, higher) vertex in one 64-bit key; sorted, a boundary edge is a
  // key that occurs once.
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * welded.triangles.size());
  for (const auto& t : welded.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = std::minmax(t[k], t[(k + 1) % 3]);
      edges.push_back(static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32 | static_cast<std::uint32_t>(b));
    }
  tbb::parallel_sort(edges.begin(), edges.end());
  std::size_t boundary = 0;
  for (std::size_t i = 0, j = 0; i < edges.size(); i = j) {
    for (j = i; j < edges.size() && edges[j] == edges[i]; ++j) {}
    boundary += j - i == 1;
  }
  if (boundary) {
    out.notes.push_back("mesh: open, " + std::to_string(boundary) + " boundary edges (a wrist without a cap?): rigged as it is; joints are not tested against the skin");
    return out;
  }
  const MeshInsideTest inside(welded);
  for (const Joint& j : skeleton.joints())
    if (!inside.contains(j.center)) out.errors.push_back("joint " + j.name + ": its centre lies outside the skin");
  return out;
}

std::string joined_errors(const HandFindings& findings) {
  std::string s;
  for (const std::string& e : findings.errors) s += (s.empty() ? "" : "; ") + e;
  return s;
}

}  // namespace handrig
