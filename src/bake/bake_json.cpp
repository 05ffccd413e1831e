#include "bake/bake_json.h"

#include <nlohmann/json.hpp>

namespace handrig {
namespace {

nlohmann::ordered_json vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

nlohmann::ordered_json errors(const BakeReport& r, double factor) {
  const auto one = [&](const SkinError& e) { return nlohmann::ordered_json{{"mean", e.mean * factor}, {"worst", e.worst * factor}}; };
  nlohmann::ordered_json out{{"fitted_lbs", one(r.fitted)}, {"with_correctives", one(r.corrected)}};
  out["distance_lbs"] = r.distance ? one(*r.distance) : nlohmann::ordered_json(nullptr);
  return out;
}

}  // namespace

std::vector<std::string> corrective_names(const BakedSkin& skin, const Skeleton& skeleton) {
  std::vector<std::string> names;
  std::vector<int> seen(skeleton.size(), 0);
  for (const Corrective& c : skin.correctives) names.push_back(skeleton.joint(c.joint).name + "_" + std::to_string(seen[c.joint]++));
  return names;
}

std::string corrective_extras_json(const BakedSkin& skin, const Skeleton& skeleton) {
  nlohmann::ordered_json joints = nlohmann::ordered_json::object(), nodes = nlohmann::ordered_json::object();
  for (const Joint& j : skeleton.joints()) {
    nlohmann::ordered_json dofs = nlohmann::ordered_json::array();
    for (const Dof& d : j.dofs) dofs.push_back({{"dof", d.name}, {"axis", vec(d.axis)}});
    joints[j.name] = dofs;
    nodes[j.name] = j.source_name.empty() ? j.name : j.source_name;
  }
  const std::vector<std::string> names = corrective_names(skin, skeleton);
  nlohmann::ordered_json targets = nlohmann::ordered_json::array();
  for (std::size_t t = 0; t < skin.correctives.size(); ++t) {
    const Corrective& c = skin.correctives[t];
    nlohmann::ordered_json drivers = nlohmann::ordered_json::array();
    for (const CorrectiveDriver& d : c.drivers) {
      nlohmann::ordered_json driver{{"joint", skeleton.joint(d.joint).name}, {"dof", skeleton.joint(d.joint).dofs[d.dof].name},
                                    {"angles", d.angles}};
      if (d.dof2 >= 0) {
        if (d.joint2 >= 0) driver["joint2"] = skeleton.joint(d.joint2).name;
        driver["dof2"] = skeleton.joint(d.second_joint()).dofs[d.dof2].name;
        driver["angles2"] = d.angles2;
      }
      driver["values"] = d.values;
      drivers.push_back(driver);
    }
    targets.push_back({{"name", names[t]}, {"region", skeleton.joint(c.joint).name}, {"drivers", drivers}});
  }
  const nlohmann::ordered_json root{{"handrig_correctives", {{"version", 1}, {"joints", joints}, {"nodes", nodes}, {"targets", targets}}}};
  return root.dump();
}

std::string bake_report_json(const BakeReport& r, int influences, int correctives, const std::string& units,
                             double mm_per_unit) {
  nlohmann::ordered_json root{{"format", "handrig-export-report"}, {"version", "1.0"},     {"units", units},
                              {"influences", influences},         {"correctives", correctives}, {"sample_poses", r.sample_poses},
                              {"held_out_poses", r.held_out_poses}, {"hand_size", r.hand_size}, {"error", errors(r, 1.0)}};
  if (mm_per_unit > 0) root["error_mm"] = errors(r, mm_per_unit);
  return root.dump(2) + "\n";
}

}  // namespace handrig
