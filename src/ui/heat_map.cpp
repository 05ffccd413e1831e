#include "ui/heat_map.h"

#include <algorithm>

#include "dffd/error.h"

namespace handrig::ui {

void heat_of_control(const Deformer& deformer, int control, std::vector<float>& out) {
  const std::vector<Influence> region = deformer.region_of_influence(control);
  out.assign(deformer.vertex_count(), 0.0f);
  double peak = 0;
  for (const Influence& i : region) peak = std::max(peak, i.u);
  if (peak <= 0) return;
  for (const Influence& i : region) out[i.vertex] = static_cast<float>(std::clamp(i.u / peak, 0.0, 1.0));
}

std::vector<float> rig_point_heat(const RigDeformer& rig, int point_id) {
  const auto k = rig.rig().point_index(point_id);
  if (!k) throw InputError("the rig has no control point " + std::to_string(point_id));
  std::vector<float> heat;
  heat_of_control(rig.deformer(), *k, heat);
  return heat;
}

}  // namespace handrig::ui
