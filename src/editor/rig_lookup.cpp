#include "editor/rig_lookup.h"

#include <algorithm>
#include <cstdio>
#include <unordered_set>

#include "dffd/error.h"

namespace handrig::editor {

int point_index_of(const Rig& rig, int id) {
  const std::optional<int> k = rig.point_index(id);
  if (!k) throw InputError("control point " + std::to_string(id) + " does not exist");
  return *k;
}

int wrinkle_index_of(const Rig& rig, const std::string& name) {
  const std::optional<int> w = rig.wrinkle_index(name);
  if (!w) throw InputError("no wrinkle is called \"" + name + "\"");
  return *w;
}

int joint_index_of(const Skeleton& skeleton, const std::string& name) {
  const std::optional<int> j = skeleton.find(name);
  if (!j) throw InputError("no joint is called \"" + name + "\"");
  return *j;
}

void check_point_ids(const Rig& rig, const std::vector<int>& ids, const std::string& what) {
  if (ids.empty()) throw InputError("select control points first: " + what + " works on the selected points");
  std::unordered_set<int> seen;
  for (const int id : ids) {
    point_index_of(rig, id);
    if (!seen.insert(id).second) throw InputError("control point " + std::to_string(id) + " is given twice");
  }
}

bool contains(const std::vector<int>& list, int id) { return std::find(list.begin(), list.end(), id) != list.end(); }

std::vector<int> without(const std::vector<int>& list, const std::vector<int>& remove) {
  std::vector<int> out;
  for (const int id : list)
    if (!contains(remove, id)) out.push_back(id);
  return out;
}

const Wrinkle* wrinkle_of_point(const Rig& rig, int id) {
  for (const Wrinkle& w : rig.wrinkles)
    if (contains(w.wrinkle_points, id)) return &w;
  for (const Wrinkle& w : rig.wrinkles) {
    const bool axis = w.axis_points && (w.axis_points->first == id || w.axis_points->second == id);
    if (contains(w.influenced_points, id) || axis || w.inflation_point == id) return &w;
  }
  return nullptr;
}

std::string wrinkle_label(const Wrinkle& wrinkle) { return wrinkle.dof ? wrinkle.joint + "." + *wrinkle.dof : wrinkle.joint; }

std::string format_value(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace handrig::editor
