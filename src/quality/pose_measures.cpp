#include "quality/pose_measures.h"

#include <algorithm>

#include "mesh/mesh_queries.h"
#include "quality/crosstalk.h"
#include "quality/non_finite.h"
#include "quality/bent_volume.h"
#include "quality/turned_over_faces.h"

namespace handrig::quality {
namespace {

/// The single digit whose joints `angles` bends, or -1 (none, several, or the palm's).
int bent_digit(const Skeleton& skeleton, const JointAngles& angles) {
  int digit = -2;
  for (int j = 0; j < static_cast<int>(skeleton.size()); ++j) {
    if (!bent(angles, j)) continue;
    const int d = digit_of_joint(skeleton, j);
    if (d < 0 || (digit != -2 && d != digit)) return -1;
    digit = d;
  }
  return digit < 0 ? -1 : digit;
}

}  // namespace

std::vector<int> bent_segments(const Skeleton& skeleton, const JointAngles& angles) {
  std::vector<int> out;
  for (int j = 0; j < static_cast<int>(skeleton.size()); ++j) {
    if (!bent(angles, j)) continue;
    for (const int k : {j, skeleton.joint(j).parent})
      if (k >= 0 && std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  }
  std::sort(out.begin(), out.end());
  return out;
}

PoseMeasures measure_pose(const MeasuredHand& hand, const JointAngles& angles, const std::vector<Rigid>& world,
                          std::span<const glm::dvec3> posed) {
  PoseMeasures m;
  const Mesh& rest = hand.rest;
  const Skeleton& skeleton = hand.skeleton;
  m.non_finite = non_finite_vertices(posed);
  std::vector<int> bent_joints;
  for (int j = 0; j < static_cast<int>(skeleton.size()); ++j)
    if (bent(angles, j)) bent_joints.push_back(j);
  const Flips flips =
      turned_over_faces(rest, posed, hand.bones, world, creases(rest, skeleton, hand.bones, hand.crotches, bent_joints, 0.1 * hand.hand_length));
  m.turned_over = flips.count;
  m.turned_over_away = flips.away_from_creases;
  m.turned_faces = flips.faces;
  // Volumes on the welded skin: a seam's copies would open the region along the seam.
  Mesh posed_welded = hand.welded;
  for (std::size_t u = 0; u < posed_welded.positions.size(); ++u) posed_welded.positions[u] = posed[hand.weld.first[u]];
  const std::vector<int> segments = bent_segments(skeleton, angles);
  if (!segments.empty()) m.bent_volume = bent_volume_change(hand.welded, posed_welded.positions, hand.welded_bones, segments);
  m.skin_volume = enclosed_volume(posed_welded) / enclosed_volume(hand.welded) - 1;
  if (m.non_finite == 0) {
    const SkinContacts c = skin_contacts(hand.welded, posed_welded.positions);
    m.intersecting_pairs = c.intersecting_pairs - hand.rest_contacts.intersecting_pairs;
    m.inside_vertices = c.inside_vertices - hand.rest_contacts.inside_vertices;
  } else {
    m.intersecting_pairs = m.inside_vertices = -1;
  }
  if (const int d = bent_digit(skeleton, angles); d >= 0 && hand.digits.size() > 1) {
    const DigitSkin others = digit_skin(rest, hand.bones, skeleton, hand.digit, hand.crotches, hand.digits, d, hand.mean_edge);
    m.crosstalk_measured = true;
    const Displacement beyond = largest_displacement(rest.positions, posed, others.beyond_webs);
    m.crosstalk_beyond_webs = beyond.distance;
    m.crosstalk_vertex = beyond.vertex;
    m.crosstalk_webs = largest_displacement(rest.positions, posed, others.webs).distance;
  }
  m.rigidity = rigidity_error(rest.positions, posed, hand.bones, carried_segments(skeleton, angles), world);
  m.seams = opened_seams(hand.weld, posed);
  return m;
}

std::vector<float> error_heat(const MeasuredHand& hand, const JointAngles& angles, const std::vector<Rigid>& world,
                              std::span<const glm::dvec3> posed, const PoseMeasures& measures, double full) {
  const Skeleton& skeleton = hand.skeleton;
  std::vector<int> bent_joints;
  for (int j = 0; j < static_cast<int>(skeleton.size()); ++j)
    if (bent(angles, j)) bent_joints.push_back(j);
  const std::vector<Crease> folds = creases(hand.rest, skeleton, hand.bones, hand.crotches, bent_joints, 0.1 * hand.hand_length);
  std::vector<float> heat(posed.size(), 0.0f);
  for (std::size_t v = 0; v < posed.size(); ++v) {
    const int j = hand.bones.owner[v];
    const glm::dvec3& x = hand.rest.positions[v];
    // Skin on a bent bone or in a crease blends several bones' motions: only the rest should ride rigidly.
    if ((j >= 0 && bent(angles, j)) ||
        std::any_of(folds.begin(), folds.end(), [&](const Crease& c) { return glm::distance(x, c.centre) <= c.radius; }))
      continue;
    const glm::dvec3 rigid = j < 0 ? x : world[j](x);
    heat[v] = static_cast<float>(std::clamp(glm::distance(posed[v], rigid) / full, 1e-4, 1.0));  // > 0: measured
  }
  for (const int f : measures.turned_faces)
    for (const int v : hand.rest.triangles[f]) heat[v] = 1.0f;
  return heat;
}

}  // namespace handrig::quality
