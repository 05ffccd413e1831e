#pragma once
// The frozen DFFD of the rig being edited, kept in step with edits at rest by the Deformer's local
// re-freeze. Control points are tracked by rig id, not by index: after a point is deleted and the
// deletion undone, the rig has it back at its old index while the Deformer has it appended, so
// the Deformer's control order is a permutation of the rig's.
//
// Beside the Deformer it keeps a GroupedDeformer over the rig's rigid point groups (point_groups.h),
// kept in step with every edit: a local re-freeze re-freezes the grouped terms of the rows it
// changed, a change of the groups or a full freeze all of them. The grouped terms are a function of
// the rows and the groups only, so the posed skin for a frozen state and a pose does not depend on
// the edits that led there (an undo that puts rows back bit for bit gives the skin back bit for bit).
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dffd/deformer.h"
#include "dffd/grouped_deformer.h"
#include "mesh/vertex_weld.h"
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

/// A frozen Deformer with its map between rig ids and the Deformer's control order.
struct FrozenRig {
  Deformer deformer;
  std::vector<int> ids;                 // Deformer control index -> rig id
  std::unordered_map<int, int> control;  // rig id -> Deformer control index
};

/// What one update() changed, kept by an undo step so that its undo and redo put back bit for bit
/// what the first freeze computed (a re-freeze sums the same coordinates in another order). Rows
/// name their nodes by key: a rig id, or -1 - corner for a cage corner.
struct FrozenChange {
  enum class Kind {
    none,   ///< nothing re-frozen
    local,  ///< `before` and `after` hold the re-frozen rows
    full,   ///< `other` holds the whole frozen rig on the other side of the step
    inexact,  ///< no record (a local edit failed part-way): undo and redo re-freeze
  };
  Kind kind = Kind::none;
  SavedRows before, after;
  std::shared_ptr<FrozenRig> other;
};

class LiveDeformer {
 public:
  /// Freezes `rig`'s control points over the rest mesh `rest_vertices` (V vertices, mesh units)
  /// with the rig's DFFD settings on `threads` threads (0: all cores). Throws InputError for a
  /// control set DFFD cannot use.
  LiveDeformer(const Rig& rig, std::span<const glm::dvec3> rest_vertices, int threads = 0);

  const Deformer& deformer() const { return now_.deformer; }
  /// The grouped evaluator of deformer()'s rows over the rig's point groups.
  const GroupedDeformer& grouped() const { return *grouped_; }
  /// The rig id of the Deformer's control point k.
  int id_of_control(int k) const { return now_.ids[k]; }
  /// The Deformer's index of the point with rig id `id`.
  int control_of_id(int id) const { return now_.control.at(id); }

  /// Brings the deformer from the rig `from` to the rig `to`, which differ by `edits` and possibly
  /// their DFFD settings: local re-freeze of the affected vertices, or a full freeze when the
  /// settings differ or a local edit fails. Returns what it changed, for replay(). Throws
  /// InputError when `to` cannot be frozen; the deformer then still matches `from`.
  FrozenChange update(const Rig& from, const Rig& to, const PointEdits& edits);
  /// The undo (`undo`) or redo of the step that recorded `change`: update(from, to, edits), then
  /// the rows it recorded put back — those before the step for an undo, after it for a redo — so
  /// the deformer is bit for bit what it was. `change` is updated for the next replay.
  void replay(const Rig& from, const Rig& to, const PointEdits& edits, FrozenChange& change, bool undo);
  /// The record of two consecutive updates as one (`first` then `second`), the rows now as
  /// `second` left them (a drag merged into one undo step).
  FrozenChange merged(const FrozenChange& first, const FrozenChange& second) const;
  /// Full freeze of `rig` (control order = the rig's order).
  void rebuild(const Rig& rig);
  const UpdateStats& last_update() const { return last_update_; }

  /// The posed skin: `pose` holds the control points in the rig's order (pose_control_points);
  /// `out` has V entries. A pose that moves every point group rigidly (any posed rig) takes the
  /// grouped evaluator, within float rounding of Deformer::deform; any other pose (a point
  /// dragged alone, a weight the rows did not expect) Deformer::deform.
  void deform(const Rig& rig, const ControlPose& pose, std::span<glm::dvec3> out) const;

 private:
  FrozenRig frozen(const Rig& rig) const;
  void apply_locally(const PointEdits& edits, SavedRows& first_seen);
  void insert(const RigPoint& point, SavedRows& first_seen);
  void remove(int id, SavedRows& first_seen);
  void change(const RigPoint& before, const RigPoint& after, SavedRows& first_seen);
  /// Counts the edit and keeps, keyed, the rows it replaced that `first_seen` does not hold yet.
  void record(const EditStats& stats, SavedRows& first_seen);
  SavedRows keyed(const SavedRows& rows) const;
  SavedRows current(const std::vector<int>& vertices) const;
  /// Puts keyed rows back; false (and nothing restored) when one names a point not here.
  bool restore(const SavedRows& rows);
  /// `rig`'s point groups by Deformer control index; their count in `count`.
  std::vector<int> groups_of_controls(const Rig& rig, int& count) const;
  /// The grouped terms frozen anew over `rig`'s groups.
  void regroup_all(const Rig& rig);
  /// The grouped terms brought in step after local edits from the control order `old_ids` that
  /// changed the rows of `vertices` (sorted, unique).
  void regroup(const Rig& rig, const std::vector<int>& old_ids, const std::vector<int>& vertices);

  std::vector<glm::dvec3> rest_;
  VertexWeld weld_;  ///< copies of one rest position (seams), closed after every deform
  int threads_;
  FrozenRig now_;
  std::optional<GroupedDeformer> grouped_;  ///< over now_.deformer's rows
  UpdateStats last_update_;
};

}  // namespace handrig::editor
