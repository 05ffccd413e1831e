#include "autorig_measures.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "dffd/finite.h"

namespace handrig::testing {
namespace {

/// The digit a joint belongs to: its ancestor one below the root (the palm's metacarpals count as
/// the root's digit, the thumb's metacarpal as the thumb's); -1 for the root.
int joint_digit(const Skeleton& s, int j) {
  if (j < 0 || s.depth(j) == 0) return -1;
  while (s.depth(j) > 1) j = s.joint(j).parent;
  return s.joint(j).name == "thumb_cmc" ? j : s.joint(j).parent;
}

bool descends_from(const Skeleton& s, int j, int ancestor) {
  for (; j >= 0; j = s.joint(j).parent)
    if (j == ancestor) return true;
  return false;
}

double bone_length(const Skeleton& s, const BoneLayout& bones, int j) { return glm::distance(bones.tips[j], s.joint(j).center); }

}  // namespace

std::vector<NamedPose> target_poses() {
  std::vector<NamedPose> poses;
  for (const char* f : {"index", "middle", "ring", "pinky"})
    for (const char* j : {"_mcp", "_pip", "_dip"}) poses.push_back({std::string(f) + j + " 90", {{std::string(f) + j, 90}}});
  poses.push_back({"thumb_mcp 90", {{"thumb_mcp", 90}}});
  poses.push_back({"thumb_ip 90", {{"thumb_ip", 90}}});
  NamedPose fist{"fist", {}};
  for (const char* f : {"index", "middle", "ring", "pinky"}) {
    fist.flex.push_back({std::string(f) + "_mcp", 85});
    fist.flex.push_back({std::string(f) + "_pip", 100});
    fist.flex.push_back({std::string(f) + "_dip", 60});
  }
  fist.flex.push_back({"thumb_mcp", 40});
  fist.flex.push_back({"thumb_ip", 50});
  poses.push_back(fist);
  return poses;
}

PoseMeasures measure_pose(const RigDeformer& deformer, const Mesh& mesh, const BoneLayout& bones, const NamedPose& pose) {
  const Skeleton& s = deformer.rig().skeleton;
  JointAngles angles = s.rest_angles();
  std::vector<int> bent;
  std::set<int> bent_digits;
  for (const auto& [name, deg] : pose.flex) {
    const int j = *s.find(name);
    angles[j][0] = deg;
    bent.push_back(j);
    bent_digits.insert(joint_digit(s, j));
  }
  const std::vector<glm::dvec3> posed = deformer.pose(angles);
  const std::vector<Rigid> fk = forward_kinematics(s, angles);
  const auto& x = mesh.positions;
  PoseMeasures m;
  m.pose = pose.name;
  for (const glm::dvec3& p : posed) m.non_finite += !is_finite(p);

  for (std::size_t v = 0; v < x.size(); ++v) {
    const int o = bones.owner[v];
    if (o < 0) continue;
    // Crosstalk: a vertex of another digit beyond its web (its phalanges but the proximal one's
    // half next to the palm), when one digit bends.
    const int d = joint_digit(s, o);
    if (bent.size() == 1 && d >= 0 && d != s.order().front() && !bent_digits.count(d)) {
      const int depth = s.depth(o);
      const glm::dvec3 c = s.joint(o).center;
      const double along = glm::dot(x[v] - c, glm::normalize(bones.tips[o] - c));
      if (depth >= 3 || (depth == 2 && along > 0.5 * bone_length(s, bones, o)))
        m.crosstalk = std::max(m.crosstalk, glm::distance(posed[v], x[v]));
    }
    // Rigidity: a segment beyond the next joint from the bent one, away from its joints.
    if (bent.size() == 1 && descends_from(s, o, bent[0]) && s.depth(o) >= s.depth(bent[0]) + 2) {
      const double half = 0.5 * bone_length(s, bones, o);
      bool away = glm::distance(x[v], s.joint(o).center) > half;
      for (std::size_t k = 0; k < s.size(); ++k)
        if (s.joint(k).parent == o) away = away && glm::distance(x[v], s.joint(k).center) > half;
      if (away) m.rigidity = std::max(m.rigidity, glm::distance(posed[v], fk[o](x[v])));
    }
  }

  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const glm::dvec3 n = glm::cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]);
    if (glm::length(n) == 0) continue;
    ++m.faces;
    const int o = bones.owner[t[0]];
    const glm::dmat3 r = o >= 0 ? fk[o].rotation : glm::dmat3(1.0);
    const glm::dvec3 n2 = glm::cross(posed[t[1]] - posed[t[0]], posed[t[2]] - posed[t[0]]);
    if (!(glm::dot(n2, r * n) < 0)) continue;
    ++m.flipped;
    const glm::dvec3 centre = (x[t[0]] + x[t[1]] + x[t[2]]) / 3.0;
    bool crease = false;
    for (const int j : bent) {
      const int p = s.joint(j).parent;
      const double radius = 0.5 * std::min(bone_length(s, bones, j), p >= 0 ? bone_length(s, bones, p) : INFINITY);
      crease = crease || glm::distance(centre, s.joint(j).center) < radius;
    }
    m.flipped_away += !crease;
    if (!crease) m.away_faces.push_back(static_cast<int>(f));
  }
  return m;
}

WorstMeasures measure_targets(const RigDeformer& deformer, const Mesh& mesh, const BoneLayout& bones) {
  WorstMeasures w;
  for (const NamedPose& pose : target_poses()) {
    const PoseMeasures m = measure_pose(deformer, mesh, bones, pose);
    w.non_finite = std::max(w.non_finite, m.non_finite);
    if (m.crosstalk >= w.crosstalk.crosstalk) w.crosstalk = m;
    if (m.rigidity >= w.rigidity.rigidity) w.rigidity = m;
    if (pose.name == "fist") w.fist = m;
  }
  return w;
}

}  // namespace handrig::testing
