#pragma once
// Inflation curves calibrated by measurement: each joint is bent to a few angles and its inflation
// points' weights are solved so that the skin keeps the bent segments' volume (the measure of
// `handrig quality`, quality/bent_volume.h: the closed skin's volume change over the rest volume
// of the bent joint's bone and its parent's, segment_volume.h).
//
// At a joint the skin rides on (a finger's MCP) the skin between the wrinkle line and the points
// that turn with the bones spans the crease by chords, and the neighbours' web skin is drawn in:
// weighting that only follows the bones cannot keep the volume, an inflation point that weighs
// more can (DESIGN.md §2: weights attract). How much more depends on the hand and its mesh, so it
// is measured rather than set: per joint and angle, one factor s scales the default curve's rise,
// w(a) = 1 + s (c(a) - 1), for every inflation point of the joint's wrinkles (the flexor side's,
// and the knuckle point's where there is one), s found by bisection between 0 (weight 1) and the
// largest weight allowed. An s that turns more of the skin's faces over (against the rest normal
// turned by the face's bone) than the default curve does is not taken.
//
// Cost: one freeze, of the skin near the calibrated joints only (vertices within `reach` bone
// lengths of one of their centres, plus the mesh's extreme vertices, so the cage is the same);
// each joint's bends are evaluated on its own part of it, the rest carried rigidly by its bone, as
// the DFFD carries it in a single bend.
#include <span>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "rig/bone_layout.h"
#include "rig/rig.h"

namespace handrig {

struct InflationCalibrationOptions {
  /// Flex angles (degrees, clamped to the DOF's limits) at which the curve is calibrated.
  std::vector<double> angles{45, 90};
  /// Volume change (a share of the bent segments' rest volume) within which the default curve is
  /// kept, and within which the bisection stops.
  double tolerance = 0.01;
  /// The largest weight an inflation point may take.
  double max_weight = 60;
  /// Bisection steps per angle after the bracket is found.
  int steps = 6;
  /// Skin frozen for a joint's bends: within this many of its bone's lengths of its centre.
  double reach = 1.25;
  /// Joints calibrated, by name suffix (`_mcp`: every finger's MCP and the thumb's).
  std::vector<std::string> suffixes{"_mcp", "_pip", "_dip", "_ip"};
};

/// What the calibration measured at one joint and angle.
struct CalibratedAngle {
  double angle = 0;   ///< degrees, as posed
  double before = 0;  ///< volume change with the default curve
  double after = 0;   ///< with the calibrated one
  double factor = 1;  ///< s
  int turned_before = 0, turned_after = 0;  ///< faces of the frozen skin turned over
};

struct CalibratedJoint {
  std::string joint;
  std::vector<CalibratedAngle> angles;
};

/// Calibrates the inflation curves of `rig`'s wrinkles in place (rig.wrinkles[].inflation_curve)
/// over its rest skin `mesh` (closed, welded) with `bones` (bone_layout of the same skin and
/// skeleton). The rig must be valid (check_rig). Joints without an inflation point are skipped.
std::vector<CalibratedJoint> calibrate_inflation(Rig& rig, const Mesh& mesh, const BoneLayout& bones,
                                                 const InflationCalibrationOptions& options = {});

}  // namespace handrig
