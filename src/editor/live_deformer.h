#pragma once
// The frozen DFFD of the rig being edited, kept in step with edits at rest by the Deformer's local
// re-freeze. Control points are tracked by rig id, not by index: after a point is deleted and the
// deletion undone, the rig has it back at its old index while the Deformer has it appended, so
// the Deformer's control order is a permutation of the rig's.
#include <cstddef>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dffd/deformer.h"
#include "rig/rig.h"

namespace handrig::editor {

/// The point-level part of a rig edit, as the deformer needs it.
struct PointEdits {
  std::vector<int> removed;                            ///< ids
  std::vector<RigPoint> inserted;                      ///< new points
  std::vector<std::pair<RigPoint, RigPoint>> changed;  ///< (before, after), same id
  bool empty() const { return removed.empty() && inserted.empty() && changed.empty(); }
};

/// What the last update() or rebuild() re-froze.
struct UpdateStats {
  bool full = false;           ///< everything (settings changed, the cage moved, or a rebuild)
  /// Vertices whose coordinates were recomputed, as the Deformer's edits report them (a weight
  /// change that rebuilds the rows holding a point is not counted).
  std::size_t recomputed = 0;
};

class LiveDeformer {
 public:
  /// Freezes `rig`'s control points over the rest mesh `rest_vertices` (V vertices, mesh units)
  /// with the rig's DFFD settings on `threads` threads (0: all cores). Throws InputError for a
  /// control set DFFD cannot use.
  LiveDeformer(const Rig& rig, std::span<const Vec3> rest_vertices, int threads = 0);

  const Deformer& deformer() const { return deformer_; }
  /// The rig id of the Deformer's control point k.
  int id_of_control(int k) const { return ids_[k]; }
  /// The Deformer's index of the point with rig id `id`.
  int control_of_id(int id) const { return control_.at(id); }

  /// Brings the deformer from the rig `from` to the rig `to`, which differ by `edits` and possibly
  /// their DFFD settings: local re-freeze of the affected vertices, or a full freeze when the
  /// settings differ or a local edit fails. Throws InputError when `to` cannot be frozen; the
  /// deformer then still matches `from`.
  void update(const Rig& from, const Rig& to, const PointEdits& edits);
  /// Full freeze of `rig` (control order = the rig's order).
  void rebuild(const Rig& rig);
  const UpdateStats& last_update() const { return last_update_; }

  /// The posed skin: `pose` holds the control points in the rig's order (pose_control_points);
  /// `out` has V entries.
  void deform(const Rig& rig, const ControlPose& pose, std::span<Vec3> out) const;

 private:
  void apply_locally(const PointEdits& edits);
  void insert(const RigPoint& point);
  void remove(int id);
  void change(const RigPoint& before, const RigPoint& after);
  void record(const EditStats& stats);

  std::vector<Vec3> rest_;
  int threads_;
  Deformer deformer_;
  std::vector<int> ids_;                 // Deformer control index -> rig id
  std::unordered_map<int, int> control_;  // rig id -> Deformer control index
  UpdateStats last_update_;
};

}  // namespace handrig::editor
