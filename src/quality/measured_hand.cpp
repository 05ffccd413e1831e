#include "quality/measured_hand.h"

#include <algorithm>

#include "rig/digit_gap_layers.h"

namespace handrig::quality {

int digit_of_joint(const Skeleton& skeleton, int j) {
  if (skeleton.depth(j) < 1) return -1;
  if (skeleton.depth(j) == 1) return skeleton.joint(j).name == "thumb_cmc" ? j : -1;
  while (skeleton.depth(j) > 1) j = skeleton.joint(j).parent;
  return j;
}

MeasuredHand measured_hand(const Mesh& rest, const Skeleton& skeleton, const std::map<std::string, glm::dvec3>& tips) {
  MeasuredHand h;
  h.rest = rest;
  h.skeleton = skeleton;
  h.bones = bone_layout(rest.positions, skeleton, tips);
  h.digit = vertex_digits(skeleton, h.bones);
  for (int j = 0; j < static_cast<int>(skeleton.size()); ++j) {
    const int d = digit_of_joint(skeleton, j);
    if (d >= 0 && std::find(h.digits.begin(), h.digits.end(), d) == h.digits.end()) h.digits.push_back(d);
  }
  std::sort(h.digits.begin(), h.digits.end());
  const std::optional<int> thumb = skeleton.find("thumb_cmc");
  std::vector<int> fingers;
  for (const int d : h.digits)
    if (!thumb || d != *thumb) fingers.push_back(d);
  h.crotches = web_crotches(rest, h.bones, skeleton, h.digit, fingers);
  if (thumb && !skeleton.order().empty())
    for (const Crotch& c : web_crotches(rest, h.bones, skeleton, h.digit, {*thumb, skeleton.order().front()})) h.crotches.push_back(c);
  h.weld = weld_equal_positions(rest.positions);
  h.welded = welded_mesh(rest, h.weld);
  h.welded_bones = h.bones;
  h.welded_bones.owner.resize(h.weld.first.size());
  for (std::size_t u = 0; u < h.weld.first.size(); ++u) h.welded_bones.owner[u] = h.bones.owner[h.weld.first[u]];
  const glm::dvec3 root = skeleton.joint(skeleton.order().front()).center;
  for (const glm::dvec3& t : h.bones.tips) h.hand_length = std::max(h.hand_length, glm::distance(root, t));
  double sum = 0;
  for (const auto& t : rest.triangles)
    for (int k = 0; k < 3; ++k) sum += glm::distance(rest.positions[t[k]], rest.positions[t[(k + 1) % 3]]);
  h.mean_edge = rest.triangles.empty() ? 0 : sum / (3.0 * static_cast<double>(rest.face_count()));
  h.rest_contacts = skin_contacts(h.welded, h.welded.positions);
  return h;
}

}  // namespace handrig::quality
