#pragma once
// The paper's hand rig built automatically from a skin mesh and a skeleton (DESIGN.md §3):
// for every bending joint a wrinkle — a line of constraint points on the skin around the joint,
// its two axis points, standard points spawned from triangles over the segment the joint moves,
// an inflation point on the flexor side — and the metacarpal wrinkles, which take the wrist's
// axis and share the points between neighbouring metacarpals; dense layers of points in the gaps
// between the digits keep one finger's bend from moving the others.
#include <functional>
#include <map>
#include <string>

#include "mesh/mesh.h"
#include "rig/autorig_repair.h"
#include "rig/inflation_calibration.h"
#include "rig/rig.h"

namespace handrig {

/// Rounds of the repair pass (on by default; `autorig --no-repair` turns it off): enough for every
/// hand tested (the bundled and family hands stop after 2 to 4, when a round keeps no new point).
inline constexpr int kRepairRounds = 6;

/// AutorigOptions::knuckle_reach that puts the knuckle points at the corner of the two bones' backs
/// at 90 degrees (1 / cos 45 degrees).
inline constexpr double kKnuckleReach = 1.41421356237309515;

struct AutorigOptions {
  /// Spacing of the spawned standard points, as a fraction of the hand's length (the skeleton's
  /// root-to-fingertip extent).
  double spacing = 0.035;
  /// Where the mesh resolves a bone's skin coarsely (bone_feature_size.h: its edges at least
  /// `coarse_edge` of the skin's distance from the bone, a digit crossed by fewer than about 16
  /// edges around), the points spawned over it come closer, about one to a triangle: spacing at most
  /// `radius_spacing`, offset at most `radius_offset` of that distance (so a thinner digit gets
  /// closer points). On a finer mesh (the bundled hand's edges are 0.08 to 0.19 of it) they keep
  /// `spacing` and `offset`: closer points there turn more of the fist's faces over.
  double coarse_edge = 0.4;
  double radius_spacing = 0.5;
  double radius_offset = 0.3;
  /// How far out along its triangle's normal a spawned point sits, as a fraction of the length.
  double offset = 0.015;
  /// Points on a closed wrinkle line (open lines get the share of them that lies in their band).
  int line_points = 12;
  /// The same for a finger's PIP and DIP where the mesh resolves the joint's bone coarsely
  /// (`coarse_edge`): the line takes the skin vertex nearest the joint's plane in each of this many
  /// sectors about the bone, so that it binds the whole ring there. On the family's 1,200-vertex
  /// hands 20 on every line turned the fewest of the fist's faces over of 8, 12, 16, 20, 24 and 32,
  /// but on the MCPs' lines it added bent volume (short fingers 8.0% to 10.6%) and on the thumb's
  /// crosstalk (tucked thumb 0.047% to 0.52%). The bundled hand is not coarse: its rig is unchanged.
  int coarse_line_points = 20;
  /// The same for the thumb's lines and the wrist's where the joint's bone is resolved coarsely.
  /// The fingers' MCP lines keep `line_points`: 16 there turned fewer of the fist's faces over on
  /// the family's 1,200-vertex hands (the curled one 30 to 24, with a clearance of 0.5 below) but
  /// lost more of the curled hand's bent volume at its middle MCP 90 (17.2% to 18.7%).
  int coarse_other_line_points = 16;
  /// Dense layers of points in the gaps between digits (digit_gap_layers.h), so that bending one
  /// finger leaves the others' skin still: over skin nearer than `gap_layer_reach` (a fraction of
  /// the length) to another digit and facing it (normal within acos(`gap_layer_facing`) of the way
  /// there, which leaves out the webs) and wider than `gap_layer_min_gap` (narrower, at a web's
  /// crotch, two digits' dense points shear the skin between them when both bend), a
  /// `gap_layer_fraction` of the gap out, `gap_layer_spacing` gaps apart. The palm counts as a digit,
  /// so the thumb is kept apart from it too. Reach 0: no layers.
  double gap_layer_reach = 0.09;
  double gap_layer_min_gap = 0.01;
  double gap_layer_facing = 0.2;
  double gap_layer_fraction = 0.4;
  double gap_layer_spacing = 0.4;
  /// A cap of points beyond each digit's tip (digit_tip_caps.h), `offset` out, `spacing` apart,
  /// moved by the tip's joint. Off by default: on the family it changed the measures by a face of
  /// the fist at most (the points spawned over the tips already close them), and on the bundled
  /// hand it moves the fingertips' skin by up to 0.4 mm in a curled pose.
  bool tip_caps = false;
  /// The inflation curve of every wrinkle that has an inflation point: weight against flex angle.
  InflationCurve inflation_curve{{0, 1}, {90, 4}};
  /// Knuckle points (knuckle_points.h): over the back of each MCP, `knuckle_reach` times the skin's
  /// distance from the joint's centre out (sqrt 2: at 90 degrees, the corner of the two bones'
  /// backs), turned by half the angle, weighing `knuckle_curve` against flex. Reach 0: none. At the
  /// middle MCP 90 of the family's coarse hand the bent segments lose 13.3% without them, 12.4%,
  /// 11.7% and 10.7% with weights 4, 10 and 30 at 90 degrees (the bundled hand's 7.6%, 6.6%, 6.2%,
  /// 5.9%); 30 turned over more of the fist's faces on three of the family (proportioned 27 to 31),
  /// 10 none more on any. Off by default until the bundled rig (assets/hand.rig.json) is
  /// regenerated with them (`kKnuckleReach` turns them on).
  double knuckle_reach = 0;
  InflationCurve knuckle_curve{{0, 1}, {90, 10}};
  /// No standard points are spawned over the skin within this many of the segment's spacings of a
  /// knuckle point's foot (as `inflation_clearance`).
  double knuckle_clearance = 0.8;
  /// No standard points are spawned over the skin within this many spacings of an inflation
  /// point's foot, so that the skin there has it for a natural neighbour and bulges as it weighs more:
  /// the spacing of the points spawned over that segment (closer on coarse skin, see `coarse_edge`).
  double inflation_clearance = 0.8;
  /// The same where the segment's bone is resolved coarsely (`coarse_edge`), in that segment's
  /// closer spacing: at 0.8 the skin between the inflation point's foot and the creases keeps too
  /// few points of its own, and the fist presses it into the palm (on the family's 1,200-vertex
  /// hands 0.6, with `coarse_other_line_points`, leaves 1 to 5 fewer of the fist's vertices inside the
  /// skin on every member; 0.5 lost more of the curled hand's bent volume, 0.65 kept more inside).
  double coarse_inflation_clearance = 0.6;
  /// The digits' tips where a file has tip joints (`index_tip`, ..., `thumb_tip`, mesh units): each
  /// shapes its last segment (bone_layout) instead of the skin found along the segment before.
  std::map<std::string, glm::dvec3> tips;
  /// Rounds of the repair pass after the freeze (autorig_repair.h), each adding points up to
  /// `repair_step` (a fraction of the length) from a linked vertex towards the far point; a point
  /// that would link another digit's skin (its webs included) to it is taken back. 0: none
  /// (`autorig --no-repair`).
  int repair_rounds = kRepairRounds;
  double repair_step = 0.025;
  /// After the repair pass, each joint's inflation curve calibrated by measurement so that the
  /// bent segments keep their volume (inflation_calibration.h). Off by default.
  bool calibrate_inflation = false;
  InflationCalibrationOptions calibration;
  /// Called now and then from the calling thread with the share done (0 to 1) and the stage's name.
  std::function<void(double, const std::string&)> progress;
};

/// A rig and what the repair pass did to it.
struct AutorigResult {
  Rig rig;
  RepairResult repair;  ///< the points it added (ids in `rig`), the links before and after
  std::vector<CalibratedJoint> calibration;  ///< what the inflation calibration measured, if it ran
};

/// Rigs `mesh` (rest pose; `mesh_path` is stored in the rig as written) with `skeleton`, whose
/// joints use the default hand names of DESIGN.md §3 (`wrist`, `*_cmc`, `*_mcp`, `*_pip`, `*_dip`,
/// `thumb_mcp`, `thumb_ip`). Deterministic, and independent of the order of the skeleton's joints
/// (the rig's skeleton lists them in the default hand's order). Copies of one position (seams split
/// by a file's uvs or normals, vertex_weld.h) are welded first: the rig is built on the closed skin
/// and its constraint points name each place's first copy. Throws InputError when a joint the rig needs is
/// missing or a joint's skin cannot be found (a skeleton that does not sit in the mesh).
/// Throws InputError unless `skeleton` has the joints autorig needs and every joint centre lies
/// within the mesh's box grown by its diagonal (a skeleton that does not sit in the mesh).
void check_skeleton_for_autorig(const Mesh& mesh, const Skeleton& skeleton);

Rig autorig(const Mesh& mesh, const Skeleton& skeleton, const std::string& mesh_path, const AutorigOptions& options = {});
/// The same, with the repair pass's report (its vertices are the file's: each place's first copy).
AutorigResult autorig_with_report(const Mesh& mesh, const Skeleton& skeleton, const std::string& mesh_path,
                                  const AutorigOptions& options = {});

}  // namespace handrig
