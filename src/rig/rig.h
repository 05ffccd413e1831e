#pragma once
// A hand rig (DESIGN.md §3, §4): the skin mesh's path, the DFFD settings, the control points, the
// skeleton, the wrinkles that tie control points to joints, and an optional stored pose.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dffd/control_set.h"
#include "dffd/deformer.h"
#include "rig/skeleton.h"

namespace handrig {

/// A control point of a rig. `id` is what wrinkles and files refer to; it is unique, not an index.
struct RigPoint {
  int id = 0;
  PointKind kind = PointKind::Standard;
  glm::dvec3 position;               ///< rest position, mesh units
  double weight = 1.0;         ///< > 0
  std::optional<int> vertex;   ///< constraint points: the mesh vertex they sit on
  std::optional<int> triangle;  ///< provenance of a point spawned from a pick: the triangle...
  std::optional<double> offset;  ///< ...and how far out along its normal, mesh units
  friend bool operator==(const RigPoint&, const RigPoint&) = default;
};

/// Inflation weight as a function of a joint angle: piecewise linear through `[angle, weight]`
/// knots with strictly increasing angles (degrees) and positive weights, constant beyond the ends.
using InflationCurve = std::vector<std::pair<double, double>>;

/// Evaluates `curve` at `angle` (degrees). An empty curve has no value: callers keep the point's
/// own weight.
double evaluate_curve(const InflationCurve& curve, double angle);

/// One wrinkle: the paper's data structure tying a line of skin points to a joint (DESIGN.md §3).
/// Point lists hold control point ids.
struct Wrinkle {
  std::string name;
  std::string joint;
  /// The DOF whose axis this wrinkle's axis defines and whose angle drives the inflation curve;
  /// unset: all of the joint's DOFs (the axis defines the first, the curve follows the first).
  std::optional<std::string> dof;
  std::vector<int> wrinkle_points;
  bool closed = false;
  std::optional<std::pair<int, int>> axis_points;  ///< two of wrinkle_points; axis runs first -> second
  std::optional<std::string> axis_from;             ///< or: the wrinkle whose axis this one takes
  std::vector<int> influenced_points;
  std::optional<int> inflation_point;
  InflationCurve inflation_curve;
  friend bool operator==(const Wrinkle&, const Wrinkle&) = default;
};

/// Centimetres in one unit of `units` ("m", "cm", "mm", "in"; empty: cm, DESIGN.md §4).
double centimetres_per_unit(const std::string& units);

/// `{joint: {dof: degrees}}`; joints and DOFs left out are at 0.
using PoseAngles = std::map<std::string, std::map<std::string, double>>;

struct Rig {
  std::string mesh_path;  ///< as written in the file: relative to the rig file's folder, or absolute
  std::string mesh_name;  ///< the mesh within a file that holds several (glTF, FBX); empty: its skinned or only one
  std::string up_axis;    ///< the mesh file's up axis as it says ("+Y"), empty when it does not
  std::string units;      ///< "m", "cm", "mm" or "in"; empty: not stated (DESIGN.md §4: cm)
  bool left = false;      ///< a left hand (its skeleton mirrored: flex still curls towards the palm)
  DffdOptions dffd;       ///< degree and cage (threads is not stored)
  std::vector<RigPoint> points;
  Skeleton skeleton;
  std::vector<Wrinkle> wrinkles;
  std::optional<PoseAngles> pose;

  /// Index in `points` of the point with `id`, if any.
  std::optional<int> point_index(int id) const;
  /// Index in `wrinkles` of the wrinkle called `name`, if any.
  std::optional<int> wrinkle_index(const std::string& name) const;
  /// The points as the DFFD core takes them, in `points` order.
  std::vector<ControlPoint> control_points() const;

  friend bool operator==(const Rig& a, const Rig& b);
};

}  // namespace handrig
