#include "quality/quality_report.h"

#include <algorithm>
#include <cmath>

#include "rig/posing.h"

namespace handrig::quality {

std::vector<PoseResult> measure_poses(const MeasuredHand& hand, const std::vector<Method>& methods, const std::vector<QualityPose>& poses,
                                      std::vector<std::string>& notes) {
  std::vector<PoseResult> out;
  for (const QualityPose& pose : poses) {
    const std::string name = pose.digit.empty() ? pose.kind : pose.digit + " " + pose.kind;
    const ResolvedPose resolved = resolve_pose(hand.skeleton, pose.angles, name);
    for (const std::string& c : resolved.clamped) notes.push_back(name + ": " + c);
    PoseResult r{pose, resolved.angles, {}};
    const std::vector<Rigid> world = forward_kinematics(hand.skeleton, resolved.angles);
    for (const Method& m : methods) r.measures.push_back(measure_pose(hand, resolved.angles, world, m.pose(resolved.angles)));
    out.push_back(std::move(r));
  }
  return out;
}

namespace {

void take_worse(PoseMeasures& w, const PoseMeasures& m) {
  w.non_finite = std::max(w.non_finite, m.non_finite);
  if (m.turned_over > w.turned_over) w.turned_over = m.turned_over;
  w.turned_over_away = std::max(w.turned_over_away, m.turned_over_away);
  if (std::abs(m.bent_volume) > std::abs(w.bent_volume)) w.bent_volume = m.bent_volume;
  if (std::abs(m.skin_volume) > std::abs(w.skin_volume)) w.skin_volume = m.skin_volume;
  if (m.intersecting_pairs < 0 || w.intersecting_pairs < 0) w.intersecting_pairs = -1;
  else w.intersecting_pairs = std::max(w.intersecting_pairs, m.intersecting_pairs);
  if (m.inside_vertices < 0 || w.inside_vertices < 0) w.inside_vertices = -1;
  else w.inside_vertices = std::max(w.inside_vertices, m.inside_vertices);
  if (m.crosstalk_measured) {
    w.crosstalk_measured = true;
    w.crosstalk_beyond_webs = std::max(w.crosstalk_beyond_webs, m.crosstalk_beyond_webs);
    w.crosstalk_webs = std::max(w.crosstalk_webs, m.crosstalk_webs);
  }
  if (m.rigidity.vertex >= 0 && (w.rigidity.vertex < 0 || !(m.rigidity.distance <= w.rigidity.distance))) w.rigidity = m.rigidity;
  w.seams.copies = std::max(w.seams.copies, m.seams.copies);
  w.seams.widest = std::max(w.seams.widest, m.seams.widest);
}

}  // namespace

std::vector<WorstRow> worst_rows(const QualityReport& report) {
  std::vector<WorstRow> rows;
  std::vector<std::string> kinds;
  for (const PoseResult& p : report.poses)
    if (std::find(kinds.begin(), kinds.end(), p.pose.kind) == kinds.end()) kinds.push_back(p.pose.kind);
  for (const std::string& kind : kinds)
    for (std::size_t m = 0; m < report.methods.size(); ++m) {
      WorstRow row{kind, report.methods[m], {}, {}, 0};
      int most = -1;
      for (const PoseResult& p : report.poses) {
        if (p.pose.kind != kind) continue;
        const PoseMeasures& x = p.measures[m];
        if (row.poses++ == 0) row.worst = x;
        else take_worse(row.worst, x);
        if (x.turned_over > most) most = x.turned_over, row.worst_flips_digit = x.turned_over > 0 ? p.pose.digit : "";
      }
      row.worst.turned_faces.clear();
      rows.push_back(std::move(row));
    }
  return rows;
}

}  // namespace handrig::quality
