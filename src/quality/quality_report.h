#pragma once
// `handrig quality`'s measurements: every pose measured for every method (the rig's DFFD and the
// baselines), and per kind of pose the worst over the digits.
#include <functional>
#include <string>
#include <vector>

#include "quality/measured_hand.h"
#include "quality/pose_measures.h"
#include "quality/quality_poses.h"

namespace handrig::quality {

/// A way of posing the skin: its name ("DFFD degree 3 + inflation", "LBS, the file's weights")
/// and the posed positions (V of them) for given angles.
struct Method {
  std::string name;
  std::function<std::vector<glm::dvec3>(const JointAngles&)> pose;
};

struct PoseResult {
  QualityPose pose;
  JointAngles angles;                  ///< resolved, clamped to the limits
  std::vector<PoseMeasures> measures;  ///< per method
};

struct QualityReport {
  std::string rig;    ///< the rig measured (its file name)
  std::string units;  ///< mesh units ("cm", "m", ...)
  std::size_t vertices = 0, faces = 0, control_points = 0;
  double hand_length = 0;  ///< mesh units
  std::vector<std::string> methods;
  std::vector<PoseResult> poses;
  std::vector<std::string> notes;  ///< angles clamped, baselines left out
};

/// Poses the skin for each pose with each method and measures it.
std::vector<PoseResult> measure_poses(const MeasuredHand& hand, const std::vector<Method>& methods, const std::vector<QualityPose>& poses,
                                      std::vector<std::string>& notes);

/// One line of the summary: a kind of pose and a method, the worst of each measure over the
/// poses of that kind (the largest count or distance, the volume change farthest from 0).
struct WorstRow {
  std::string kind, method;
  PoseMeasures worst;
  std::string worst_flips_digit;  ///< the digit with the most faces turned over, empty for none
  int poses = 0;
};
std::vector<WorstRow> worst_rows(const QualityReport& report);

}  // namespace handrig::quality
