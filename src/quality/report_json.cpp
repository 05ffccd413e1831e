#include "quality/report_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace handrig::quality {
namespace {

using nlohmann::ordered_json;

ordered_json measures_json(const QualityReport& r, const PoseMeasures& m) {
  const auto length = [&](ordered_json& j, const std::string& key, double d) {
    j[key] = d;
    j[key + "_fraction"] = d / r.hand_length;
  };
  ordered_json j;
  j["non_finite"] = m.non_finite;
  j["turned_over"] = m.turned_over;
  j["turned_over_away_from_creases"] = m.turned_over_away;
  j["bent_volume_change"] = m.bent_volume;
  j["skin_volume_change"] = m.skin_volume;
  j["intersecting_pairs"] = m.intersecting_pairs < 0 ? ordered_json() : ordered_json(m.intersecting_pairs);
  j["inside_vertices"] = m.inside_vertices < 0 ? ordered_json() : ordered_json(m.inside_vertices);
  if (m.crosstalk_measured) {
    length(j, "crosstalk_beyond_webs", m.crosstalk_beyond_webs);
    length(j, "crosstalk_webs", m.crosstalk_webs);
  } else {
    j["crosstalk_beyond_webs"] = nullptr;
    j["crosstalk_webs"] = nullptr;
  }
  if (m.rigidity.vertex >= 0) {
    length(j, "rigidity", m.rigidity.distance);
    j["rigidity_vertex"] = m.rigidity.vertex;
    j["rigidity_joint"] = m.rigidity.joint;
  } else {
    j["rigidity"] = nullptr;
  }
  j["seams_opened"] = m.seams.copies;
  length(j, "seam_widest", m.seams.widest);
  // Writers never emit NaN or infinity: a broken skin's volumes are null.
  for (auto& [key, value] : j.items())
    if (value.is_number_float() && !std::isfinite(value.get<double>())) value = nullptr;
  return j;
}

}  // namespace

std::string report_json(const QualityReport& r) {
  ordered_json j;
  j["format"] = "handrig-quality";
  j["version"] = "1.0";
  j["rig"] = r.rig;
  j["units"] = r.units.empty() ? "cm" : r.units;
  j["vertices"] = r.vertices;
  j["faces"] = r.faces;
  j["control_points"] = r.control_points;
  j["hand_length"] = r.hand_length;
  j["methods"] = r.methods;
  j["poses"] = ordered_json::array();
  for (const PoseResult& p : r.poses) {
    ordered_json pose;
    pose["kind"] = p.pose.kind;
    pose["digit"] = p.pose.digit;
    pose["angles"] = p.pose.angles;
    for (std::size_t m = 0; m < r.methods.size(); ++m) pose["methods"][r.methods[m]] = measures_json(r, p.measures[m]);
    j["poses"].push_back(pose);
  }
  j["worst"] = ordered_json::array();
  for (const WorstRow& row : worst_rows(r)) {
    ordered_json w = measures_json(r, row.worst);
    w["kind"] = row.kind;
    w["method"] = row.method;
    w["poses"] = row.poses;
    j["worst"].push_back(w);
  }
  j["notes"] = r.notes;
  return j.dump(2) + "\n";
}

}  // namespace handrig::quality
