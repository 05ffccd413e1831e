#include "exchange/file_skin_weights.h"

#include "exchange/joint_names.h"

namespace handrig::exchange {

std::vector<std::vector<std::pair<std::string, double>>> file_skin_weights(const MeshFileInfo& info,
                                                                           const std::map<std::string, std::string>& joint_map) {
  std::vector<std::optional<MappedName>> mapped;
  int sides[3] = {0, 0, 0};
  for (const MeshFileInfo::Joint& j : info.joints) {
    std::optional<MappedName> m;
    if (const auto it = joint_map.find(j.name); it != joint_map.end()) m = MappedName{it->second, Side::Unknown};
    else m = map_joint_name(j.name);
    if (m) ++sides[static_cast<int>(m->side)];
    mapped.push_back(m);
  }
  // Both hands' joints: the side with more of them is the hand (as file_hand_skeleton takes it).
  const Side side = sides[1] == 0 && sides[2] == 0 ? Side::Unknown : sides[2] > sides[1] ? Side::Left : Side::Right;
  std::vector<std::string> name(info.joints.size());
  for (std::size_t k = 0; k < mapped.size(); ++k) {
    if (!mapped[k] || (mapped[k]->side != Side::Unknown && mapped[k]->side != side)) continue;
    std::string n = mapped[k]->joint;
    if (n.ends_with("_tip")) n = n.substr(0, n.size() - 4) + (n.starts_with("thumb") ? "_ip" : "_dip");
    name[k] = n;
  }
  std::vector<std::vector<std::pair<std::string, double>>> out(info.skin_weights.size());
  for (std::size_t v = 0; v < info.skin_weights.size(); ++v)
    for (const auto& [joint, weight] : info.skin_weights[v])
      out[v].emplace_back(joint >= 0 && joint < static_cast<int>(name.size()) ? name[joint] : std::string(), weight);
  return out;
}

}  // namespace handrig::exchange
