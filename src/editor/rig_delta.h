#pragma once
// The difference between two rigs, stored by an undo step instead of two whole rigs: the points
// removed, inserted and changed (with their indices, so undo puts a point back where it was), and
// whichever of the other parts changed, before and after.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "editor/live_deformer.h"
#include "rig/rig.h"

namespace handrig::editor {

/// A value before and after an edit.
template <class T>
struct Swap {
  T before;
  T after;
};

class RigDelta {
 public:
  /// The delta that turns `a` into `b`.
  static RigDelta between(const Rig& a, const Rig& b);

  /// `from` (equal to the delta's "a") turned into "b", exactly: apply(a) == b.
  Rig apply(const Rig& from) const;
  /// "b" turned back into "a", exactly: revert(b) == a.
  Rig revert(const Rig& from) const;

  /// What apply() (forward) or revert() does to the control points, for the deformer.
  PointEdits point_edits(bool forward) const;

  /// True when the two rigs are equal.
  bool empty() const;

 private:
  struct IndexedPoint {
    int index;  ///< in the rig that holds the point
    RigPoint point;
  };
  struct Side {
    std::vector<IndexedPoint> only;  ///< points of this side missing on the other, by increasing index
  };
  Side a_, b_;
  std::vector<std::pair<IndexedPoint, IndexedPoint>> changed_;  ///< (in a, in b), same id
  std::optional<Swap<std::string>> mesh_path_;
  std::optional<Swap<DffdOptions>> dffd_;
  std::optional<Swap<Skeleton>> skeleton_;
  std::optional<Swap<std::vector<Wrinkle>>> wrinkles_;
  std::optional<Swap<std::optional<PoseAngles>>> pose_;

  Rig transform(const Rig& from, bool forward) const;
};

}  // namespace handrig::editor
