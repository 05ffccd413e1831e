#include "editor/editor.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "dffd/error.h"
#include "editor/document_files.h"
#include "editor/rig_lookup.h"
#include "view/point_picking.h"

namespace handrig::editor {

Editor::Editor(RigDocument document, EditorOptions options, bool recovered)
    : Editor(prepare_document(std::move(document), options.threads), options, recovered) {}

Editor::Editor(PreparedDocument document, EditorOptions options, bool recovered)
    : options_(options), state_(std::move(document), options.viewport, options.threads) {
  if (recovered) history_.mark_never_saved();
  after_change();
}

Editor::~Editor() = default;
Editor::Editor(Editor&&) noexcept = default;
Editor& Editor::operator=(Editor&&) noexcept = default;

const Clock& Editor::clock() const { return options_.clock ? *options_.clock : steady_clock_; }

std::string Editor::run(std::unique_ptr<Command> command, bool drag) {
  std::string note = command->apply(state_);
  if (Command* target = drag ? history_.merge_target(*command) : nullptr) {
    target->absorb(*command, state_);
    history_.merged();
  } else if (command->changed()) {
    history_.push(std::move(command), drag);
  }
  after_change();
  return note;
}

std::string Editor::execute(std::unique_ptr<Command> command) { return run(std::move(command), false); }
std::string Editor::drag(std::unique_ptr<Command> command) { return run(std::move(command), true); }
void Editor::end_drag() { history_.seal(); }

std::string Editor::undo_name() const { return history_.next_undo() ? history_.next_undo()->name() : ""; }
std::string Editor::redo_name() const { return history_.next_redo() ? history_.next_redo()->name() : ""; }

std::string Editor::undo() {
  Command* step = history_.next_undo();
  if (!step) throw InputError("nothing to undo");
  step->revert(state_);
  history_.undone();
  after_change();
  return step->name();
}

std::string Editor::redo() {
  Command* step = history_.next_redo();
  if (!step) throw InputError("nothing to redo");
  step->apply(state_);
  history_.redone();
  after_change();
  return step->name();
}

void Editor::after_change() {
  state_.dirty = history_.dirty();
  if (!state_.dirty || history_.position() == autosaved_position_)
    unsaved_since_.reset();
  else if (!unsaved_since_)
    unsaved_since_ = clock().now_seconds();
}

void Editor::set_viewport(view::Viewport viewport) {
  if (viewport.width <= 0 || viewport.height <= 0)
    throw InputError("a viewport needs a positive width and height, got " + std::to_string(viewport.width) + "x" +
                     std::to_string(viewport.height));
  state_.view.viewport = viewport;
  set_view(state_.view.named_view);
}

void Editor::set_view(view::NamedView named) {
  state_.view.named_view = named;
  set_camera(view::frame_box(state_.skin_box(), named, state_.view.viewport.aspect()));
}

void Editor::orbit(double dyaw_deg, double dpitch_deg) { state_.view.camera.orbit(dyaw_deg, dpitch_deg); }
void Editor::set_camera(const view::Camera& camera) {
  const bool orthographic = state_.view.camera.orthographic;
  state_.view.camera = camera;
  state_.view.camera.orthographic = orthographic;
}
void Editor::set_orthographic(bool orthographic) { state_.view.camera.orthographic = orthographic; }
void Editor::set_tool(Tool tool) { state_.tool = tool; }

void Editor::select_points(const std::vector<int>& ids) {
  for (const int id : ids) point_index_of(state_.rig(), id);
  std::vector<int> unique;
  for (const int id : ids)
    if (!contains(unique, id)) unique.push_back(id);
  state_.selection.points = std::move(unique);
}

void Editor::set_wrinkle_step(WrinkleStep step) { state_.wrinkle_step = step; }

void Editor::add_to_selection(const std::vector<int>& ids) {
  std::vector<int> all = state_.selection.points;
  all.insert(all.end(), ids.begin(), ids.end());
  select_points(all);
}

void Editor::select_in_box(view::Pixel a, view::Pixel b, bool xray) { state_.selection.points = points_in_box(a, b, xray); }

std::vector<int> Editor::points_in_box(view::Pixel a, view::Pixel b, bool xray) const {
  const double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x), y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
  std::vector<int> ids;
  const Rig& rig = state_.rig();
  const double tolerance = visibility_tolerance();
  for (std::size_t k = 0; k < rig.points.size(); ++k) {
    const auto s = view::project(state_.view.camera, state_.view.viewport, state_.control_pose().positions[k]);
    if (s && s->pixel.x >= x0 && s->pixel.x <= x1 && s->pixel.y >= y0 && s->pixel.y <= y1 && (xray || visible_at(k, tolerance)))
      ids.push_back(rig.points[k].id);
  }
  return ids;
}

const view::SurfacePicker& Editor::picker() const {
  if (!picker_ || picker_topology_version_ != state_.topology_version()) {
    picker_ = std::make_unique<view::SurfacePicker>(state_.skin(), state_.mesh().triangles);
    picker_topology_version_ = state_.topology_version();
    picker_skin_version_ = state_.skin_version();
  } else if (picker_skin_version_ != state_.skin_version()) {
    picker_->update_positions(state_.skin());
    picker_skin_version_ = state_.skin_version();
  }
  return *picker_;
}

bool Editor::visible_at(std::size_t index, double tolerance) const {
  const glm::dvec3& p = state_.control_pose().positions[index];
  const glm::dvec3 eye = state_.view.camera.eye();
  const double reach = glm::length(p - eye);
  if (!(reach > 0)) return true;
  const std::optional<view::SurfaceHit> hit = picker().first_hit(view::Ray{eye, (p - eye) / reach});
  return !hit || hit->distance >= reach - tolerance;
}

bool Editor::point_visible(int id) const { return visible_at(static_cast<std::size_t>(point_index_of(state_.rig(), id)), visibility_tolerance()); }

double Editor::visibility_tolerance() const { return 0.005 * state_.skin_box().diagonal(); }

void Editor::select_wrinkle(const std::string& name) {
  wrinkle_index_of(state_.rig(), name);
  state_.selection.wrinkle = name;
}

void Editor::select_joint(const std::string& name) {
  joint_index_of(state_.rig().skeleton, name);
  state_.selection.joint = name;
}

void Editor::clear_selection() { state_.selection = {}; }

std::optional<SkinPick> Editor::pick_skin(view::Pixel pixel) const {
  const std::optional<view::SurfaceHit> hit = picker().first_hit(view::pixel_ray(state_.view.camera, state_.view.viewport, pixel));
  if (!hit) return std::nullopt;
  return SkinPick{hit->triangle, hit->barycentric};
}

SkinPick Editor::pick(view::Pixel pixel) {
  const std::optional<SkinPick> hit = pick_skin(pixel);
  if (!hit)
    throw InputError("the pick at pixel (" + format_value(pixel.x) + ", " + format_value(pixel.y) + ") hits nothing: the ray misses the skin");
  state_.pick = hit;
  return *hit;
}

std::optional<int> Editor::point_at(view::Pixel pixel, bool xray) const {
  const std::vector<glm::dvec3>& all = state_.control_pose().positions;
  std::vector<glm::dvec3> candidates;
  std::vector<std::size_t> index;
  const double tolerance = visibility_tolerance();
  for (std::size_t k = 0; k < all.size(); ++k) {
    const auto s = view::project(state_.view.camera, state_.view.viewport, all[k]);
    if (!s || std::hypot(s->pixel.x - pixel.x, s->pixel.y - pixel.y) > options_.point_pick_radius_px) continue;
    if (!xray && !visible_at(k, tolerance)) continue;
    candidates.push_back(all[k]);
    index.push_back(k);
  }
  const auto hit = view::pick_nearest_point(state_.view.camera, state_.view.viewport, candidates, pixel, options_.point_pick_radius_px);
  if (!hit) return std::nullopt;
  return state_.rig().points[index[hit->index]].id;
}

void Editor::save() {
  if (state_.document().path.empty()) throw InputError("the rig has no file yet: save it as a new file");
  save_as(state_.document().path);
}

void Editor::save_as(const std::string& path) {
  if (path.empty()) throw InputError("save as: no file name given");
  const WrittenMesh written = write_document(state_.document(), path, true);
  // What the autosaves held is on disk now.
  std::error_code ignored;
  std::filesystem::remove(autosave_path(path), ignored);
  if (!state_.document().path.empty()) std::filesystem::remove(autosave_path(state_.document().path), ignored);
  state_.relocate(path, written.mesh_file, written.mesh_path);
  history_.mark_saved();
  history_.seal();
  after_change();
}

std::optional<std::string> Editor::tick() {
  const std::string& path = state_.document().path;
  if (!unsaved_since_ || path.empty() || clock().now_seconds() - *unsaved_since_ < options_.autosave_delay_seconds) return std::nullopt;
  const std::string target = autosave_path(path);
  try {
    write_document(state_.document(), target, false);
  } catch (const InputError& e) {
    unsaved_since_ = clock().now_seconds();
    return std::string("autosave failed: ") + e.what();
  }
  autosaved_position_ = history_.position();
  unsaved_since_.reset();
  return "autosaved to " + target;
}

}  // namespace handrig::editor
