#pragma once
// Everything the editor shows and edits: the document (rig and rest mesh), what is derived from
// it and kept in step (the frozen DFFD, the point motions, the resolved pose, the posed skin), and
// the parts no undo step records (view, selection, tool, last pick, dirty flag). Commands change
// the document only through change_rig() and swap_document(), which keep the derived parts in
// step and change nothing when they throw. The undo and redo stacks live in the Editor beside it.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dffd/box3.h"
#include "editor/live_deformer.h"
#include "editor/prepared_document.h"
#include "editor/rig_document.h"
#include "editor/selection.h"
#include "editor/skin_pick.h"
#include "editor/tool.h"
#include "rig/posing.h"
#include "view/camera.h"
#include "view/projection.h"

namespace handrig::editor {

/// How the posed skin last changed: the vertices whose positions differ from those of skin version
/// `from` (ascending). `from` 0: unknown (a new mesh or the first pose), anything may differ.
struct SkinChange {
  std::uint64_t from = 0;
  std::vector<std::uint32_t> vertices;
};

/// The camera, the viewport it renders into, and the named view last chosen.
struct ViewState {
  view::Camera camera;
  view::Viewport viewport{960, 720};
  view::NamedView named_view = view::NamedView::three_quarter;
};

class EditorState {
 public:
  /// Freezes the document's rig over its rest mesh on `threads` threads (0: all cores), poses it
  /// with its stored pose, frames `viewport` from the three-quarter view. Throws InputError for a
  /// rig DFFD cannot use or a pose it does not fit.
  EditorState(RigDocument document, view::Viewport viewport = {960, 720}, int threads = 0);
  /// The same for a document already frozen (prepare_document); later edits freeze on `threads`.
  EditorState(PreparedDocument prepared, view::Viewport viewport = {960, 720}, int threads = 0);

  const RigDocument& document() const { return document_; }
  const Rig& rig() const { return document_.rig; }
  const Mesh& mesh() const { return document_.mesh; }  ///< rest mesh
  const LiveDeformer& deformer() const { return deformer_; }
  const PointMotions& motions() const { return motions_; }
  /// The rig's pose (rest when it has none), clamped to the joints' limits, per joint index.
  const JointAngles& angles() const { return angles_; }
  /// Positions, Jacobians and weights of the posed control points, in the rig's point order.
  const ControlPose& control_pose() const { return control_pose_; }
  /// The posed skin, V vertices, mesh units.
  const std::vector<glm::dvec3>& skin() const { return skin_; }
  /// Changes whenever skin() does (picking caches compare it); topology_version() whenever the
  /// mesh's triangles may have. Both are unique in the process: another editor's never match.
  std::uint64_t skin_version() const { return skin_version_; }
  std::uint64_t topology_version() const { return topology_version_; }
  /// The vertices the last deform moved, from the skin version before it (the renderer then sends
  /// only those and their neighbours' normals).
  const SkinChange& skin_change() const { return skin_change_; }
  /// Changes whenever the frozen rows may have (a rest edit, undo, a new document); a pose edit
  /// keeps it. Caches of the rows (heat maps) compare it.
  std::uint64_t frozen_version() const { return frozen_version_; }
  /// The axis-aligned box of the rest mesh (kept with it) and of the posed skin (computed when
  /// first asked after the skin changed): framing and overlay sizes without a pass over the vertices
  /// every frame.
  const Box3& rest_box() const { return rest_box_; }
  const Box3& skin_box() const;

  /// Replaces the rig by `next`, which differs from the current rig by `edits` at the point level
  /// (and maybe in its DFFD settings): re-freezes only the affected vertices (everything when the
  /// settings changed), then re-poses and deforms. Throws InputError when `next` cannot be frozen
  /// or posed; the state is then unchanged. Returns what the freeze changed, for replay_rig().
  FrozenChange change_rig(Rig next, const PointEdits& edits);
  /// The same for the undo (`undo`) or redo of the step that recorded `change`: the frozen rows
  /// come back bit for bit as they were before (undo) or after (redo) that step.
  void replay_rig(Rig next, const PointEdits& edits, FrozenChange& change, bool undo);
  /// Exchanges the document and its frozen deformer with `other` (a rig and mesh made elsewhere:
  /// auto-rig, morphology; or the one an undo step kept), then poses and deforms; no freeze. Keeps
  /// the document's path. Throws InputError when `other` cannot be posed; nothing is exchanged then.
  void swap_document(PreparedDocument& other);
  /// Records where the document now lives (after a save), outside the undo history: its path and
  /// the rig's mesh path as written there.
  void relocate(const std::string& path, const std::string& mesh_file, const std::string& mesh_path);

  /// The threads freezes use (0: all cores).
  int threads() const { return threads_; }

  ViewState view;
  Selection selection;
  Tool tool = Tool::select;
  WrinkleStep wrinkle_step = WrinkleStep::line;  ///< what the Wrinkle tool's clicks do
  std::optional<SkinPick> pick;  ///< the last pick on the skin, which spawning uses
  bool dirty = false;            ///< unsaved changes (the Editor keeps it)

 private:
  void repose();
  /// Poses `next`, re-freezes through `refreeze(next)`, deforms, and only then takes it;
  /// `rows_change`: the refreeze may change the frozen rows.
  void adopt(Rig next, const std::function<void(const Rig&)>& refreeze, bool rows_change);
  /// `spare_` (just deformed) becomes the skin; `known`: it has the previous skin's vertex count
  /// and topology, so the change is listed.
  void take_skin(bool known);

  RigDocument document_;
  int threads_;
  LiveDeformer deformer_;
  PointMotions motions_;
  JointAngles angles_;
  ControlPose control_pose_;
  std::vector<glm::dvec3> skin_;
  std::vector<glm::dvec3> spare_;  // the skin before the last deform, the next deform's output
  SkinChange skin_change_;
  std::uint64_t skin_version_ = 0;  // fresh_version() from the first pose on
  std::uint64_t topology_version_;
  std::uint64_t frozen_version_;
  Box3 rest_box_;
  mutable std::optional<Box3> skin_box_;
};

/// The axis-aligned box of a set of points (the posed skin, for framing).
Box3 box_of(const std::vector<glm::dvec3>& points);

}  // namespace handrig::editor
