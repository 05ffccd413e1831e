#include "editor/editor_state.h"

#include <atomic>
#include <functional>
#include <utility>

#include "dffd/box3.h"
#include "dffd/error.h"
#include "mesh/vertex_changes.h"
#include "rig/rig_file.h"

namespace handrig::editor {
namespace {

/// What posing a rig gives, computed before anything is committed.
struct Posed {
  PointMotions motions;
  JointAngles angles;
  ControlPose control_pose;
};

Posed pose_rig(const Rig& rig) {
  Posed p;
  p.motions = assign_point_motions(rig);
  p.angles = rig.pose ? resolve_pose(rig.skeleton, *rig.pose, "pose").angles : rig.skeleton.rest_angles();
  p.control_pose = pose_control_points(rig, p.motions, p.angles);
  return p;
}

/// A version number no other state of this process has had: a new editor's first skin and mesh
/// must not pass for the ones a renderer kept from the editor before it.
std::uint64_t fresh_version() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1);
}

}  // namespace

Box3 box_of(const std::vector<glm::dvec3>& points) {
  Box3 box;
  for (const glm::dvec3& p : points) box.extend(p);
  return box;
}

EditorState::EditorState(RigDocument document, view::Viewport viewport, int threads)
    : EditorState(prepare_document(std::move(document), threads), viewport, threads) {}

EditorState::EditorState(PreparedDocument prepared, view::Viewport viewport, int threads)
    : document_(std::move(prepared.document)),
      threads_(threads),
      deformer_(std::move(prepared.deformer)),
      topology_version_(fresh_version()),
      frozen_version_(fresh_version()),
      rest_box_(box_of(document_.mesh.positions)) {
  repose();
  view.viewport = viewport;
  view.camera = view::frame_box(box_of(skin_), view.named_view, viewport.aspect());
}

const Box3& EditorState::skin_box() const {
  if (!skin_box_) skin_box_ = box_of(skin_);
  return *skin_box_;
}

void EditorState::take_skin(bool known) {
  if (known && spare_.size() == skin_.size()) {
    changed_vertices(skin_, spare_, skin_change_.vertices);
    skin_change_.from = skin_version_;
  } else {
    skin_change_ = {};
  }
  std::swap(skin_, spare_);
  skin_version_ = fresh_version();
  skin_box_.reset();
}

void EditorState::repose() {
  Posed p = pose_rig(document_.rig);
  spare_.resize(document_.mesh.vertex_count());
  deformer_.deform(document_.rig, p.control_pose, spare_);
  motions_ = std::move(p.motions);
  angles_ = std::move(p.angles);
  control_pose_ = std::move(p.control_pose);
  take_skin(false);
}

FrozenChange EditorState::change_rig(Rig next, const PointEdits& edits) {
  FrozenChange change;
  const bool rows_change = !edits.empty() || !same_rows_settings(next.dffd, rig().dffd);
  adopt(std::move(next), [&](const Rig& to) { change = deformer_.update(document_.rig, to, edits); }, rows_change);
  return change;
}

void EditorState::replay_rig(Rig next, const PointEdits& edits, FrozenChange& change, bool undo) {
  adopt(std::move(next), [&](const Rig& to) { deformer_.replay(document_.rig, to, edits, change, undo); }, true);
}

void EditorState::adopt(Rig next, const std::function<void(const Rig&)>& refreeze, bool rows_change) {
  Posed p = pose_rig(next);
  if (rows_change) frozen_version_ = fresh_version();  // before the refreeze: a failed one may have changed rows
  refreeze(next);
  spare_.resize(document_.mesh.vertex_count());
  try {
    deformer_.deform(next, p.control_pose, spare_);
  } catch (const InputError&) {
    deformer_.rebuild(document_.rig);
    throw;
  }
  document_.rig = std::move(next);
  motions_ = std::move(p.motions);
  angles_ = std::move(p.angles);
  control_pose_ = std::move(p.control_pose);
  take_skin(true);
}

void EditorState::swap_document(PreparedDocument& other) {
  Posed p = pose_rig(other.document.rig);
  std::vector<glm::dvec3> skin(other.document.mesh.vertex_count());
  other.deformer.deform(other.document.rig, p.control_pose, skin);
  Box3 rest_box = box_of(other.document.mesh.positions);
  std::swap(document_.rig, other.document.rig);
  std::swap(document_.mesh, other.document.mesh);
  std::swap(document_.mesh_file, other.document.mesh_file);
  std::swap(document_.base_colour, other.document.base_colour);
  std::swap(deformer_, other.deformer);
  motions_ = std::move(p.motions);
  angles_ = std::move(p.angles);
  control_pose_ = std::move(p.control_pose);
  spare_ = std::move(skin);
  take_skin(false);
  topology_version_ = fresh_version();
  frozen_version_ = fresh_version();
  rest_box_ = rest_box;
}

void EditorState::relocate(const std::string& path, const std::string& mesh_file, const std::string& mesh_path) {
  document_.path = path;
  document_.mesh_file = mesh_file;
  document_.rig.mesh_path = mesh_path;
}

}  // namespace handrig::editor
