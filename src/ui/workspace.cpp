#include "ui/workspace.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>

#include "dffd/error.h"
#include "editor/animation_edit.h"
#include "editor/document_files.h"
#include "editor/import_document.h"
#include "editor/open_hand_checks.h"
#include "editor/rig_export.h"
#include "editor/pose_library.h"
#include "editor/pose_commands.h"
#include "editor/rig_commands.h"
#include "mesh/mesh_io.h"
#include "rig/autorig.h"
#include "rig/default_skeleton_fit.h"
#include "rig/pose_file.h"
#include "ui/framing.h"

namespace handrig::ui {
namespace fs = std::filesystem;

namespace {

std::string file_name(const std::string& path) { return path.empty() ? "untitled" : fs::path(path).filename().string(); }

/// `document` checked and frozen (on the worker), the progress saying so from `fraction` on.
std::shared_ptr<editor::PreparedDocument> frozen(editor::RigDocument document, int threads, WorkProgress& progress, double fraction) {
  progress.set("freezing " + std::to_string(document.mesh.vertex_count()) + " vertices over " +
                   std::to_string(document.rig.points.size()) + " control points",
               fraction);
  return std::make_shared<editor::PreparedDocument>(editor::prepare_document(std::move(document), threads));
}
/// The rig's name without its extensions: "finger" for finger.rig.json.
std::string stem_of(const std::string& path) {
  std::string name = file_name(path);
  for (const char* ext : {".json", ".rig"})
    if (name.ends_with(ext)) name.resize(name.size() - std::string(ext).size());
  return name;
}

}  // namespace

Workspace Workspace::open(const std::string& path, editor::EditorOptions options) {
  editor::RigDocument document = editor::open_document(path);
  const editor::OpenFindings findings = editor::open_hand_checks(document);
  Workspace workspace(editor::Editor(std::move(document), options), options);
  if (!findings.errors.empty())
    workspace.warn(editor::open_status(file_name(path), findings));
  else if (!findings.notes.empty())
    workspace.note(editor::open_status(file_name(path), findings));
  workspace.load_animation_or_warn();
  if (const auto autosave = editor::newer_autosave(path)) workspace.dialogs.recovery = RecoveryOffer{path, *autosave};
  return workspace;
}

Workspace::Workspace(editor::Editor editor, editor::EditorOptions options)
    : options_(options), editor_(std::make_unique<editor::Editor>(std::move(editor))) {
  note("opened " + file_name(state().document().path));
}

void Workspace::timed(std::unique_ptr<editor::Command> command, EditKind kind, bool drag) {
  const auto start = std::chrono::steady_clock::now();
  const std::string note = drag ? editor_->drag(std::move(command)) : editor_->execute(std::move(command));
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  (kind == EditKind::rest ? timings.freeze_ms : timings.deform_ms) = ms;
  if (!note.empty()) this->note(note);
}

void Workspace::edit(std::unique_ptr<editor::Command> command, EditKind kind) {
  const std::string name = command->name();
  note(name);
  timed(std::move(command), kind, false);
}

void Workspace::drag(std::unique_ptr<editor::Command> command, EditKind kind) {
  note(command->name());
  timed(std::move(command), kind, true);
}

void Workspace::end_drag() { editor_->end_drag(); }
void Workspace::undo() { note("undid " + editor_->undo()); }
void Workspace::redo() { note("redid " + editor_->redo()); }

void Workspace::set_viewport(view::Viewport viewport) {
  const view::Viewport& now = state().view.viewport;
  if (framed_ && now.width == viewport.width && now.height == viewport.height) return;
  const view::Camera camera = state().view.camera;
  editor_->set_viewport(viewport);
  if (framed_) editor_->set_camera(camera);
  else set_view(state().view.named_view);
  framed_ = true;
}

void Workspace::set_view(view::NamedView view) {
  editor_->set_view(view);
  editor_->set_camera(framed_view(state(), view, free_fraction));
  note(view::to_string(view) + " view");
}

void Workspace::toggle_orthographic() {
  editor_->set_orthographic(!state().view.camera.orthographic);
  note(state().view.camera.orthographic ? "orthographic view" : "perspective view");
}

void Workspace::frame_all() { editor_->set_camera(framed_all(state(), free_fraction)); }

void Workspace::frame_selected() {
  editor_->set_camera(framed_selection(state(), free_fraction));
  note("framed the selection");
}

void Workspace::save() {
  if (state().document().path.empty()) return show_file_dialog(FilePurpose::save_rig_as);
  editor_->save();
  keep_animation_beside();
  note("saved " + state().document().path);
}

void Workspace::save_as(const std::string& path) {
  editor_->save_as(path);
  keep_animation_beside();
  note("saved " + path);
  keep_user_settings(path);
}

void Workspace::replace_editor(editor::PreparedDocument document, bool recovered) {
  editor::EditorOptions options = options_;
  options.viewport = state().view.viewport;
  auto next = std::make_unique<editor::Editor>(std::move(document), options, recovered);
  editor_ = std::move(next);
  framed_ = false;
  set_viewport(options.viewport);
}

void Workspace::open_now(const std::string& path, bool recover) {
  const int threads = options_.threads;
  start_work((recover ? "recover " : "open ") + file_name(path), [path, recover, threads](WorkProgress& progress) -> Action {
    progress.set("reading " + path, 0.05);
    editor::RigDocument document = recover ? editor::recover_document(path) : editor::open_document(path);
    const editor::OpenFindings findings = editor::open_hand_checks(document);
    auto prepared = frozen(std::move(document), threads, progress, 0.3);
    return [prepared, path, recover, findings](Workspace& w) {
      w.replace_editor(std::move(*prepared), recover);
      if (recover) {
        w.note("recovered " + editor::autosave_path(path) + " (not saved yet)");
      } else {
        if (findings.errors.empty())
          w.note(editor::open_status(path, findings));
        else
          w.warn(editor::open_status(path, findings));
        w.load_animation_or_warn();
        w.keep_user_settings(path);
        if (const auto autosave = editor::newer_autosave(path)) w.dialogs.recovery = RecoveryOffer{path, *autosave};
      }
    };
  });
}

void Workspace::import_now(const std::string& path) {
  const int threads = options_.threads;
  start_work("import " + file_name(path), [path, threads](WorkProgress& progress) -> Action {
    progress.set("reading " + path + ", its skeleton or the default one fitted, placing control points", 0.02);
    editor::ImportedDocument imported = editor::imported_document(path);
    const std::string from = imported.skeleton_from;
    auto prepared = frozen(std::move(imported.document), threads, progress, 0.5);
    return [prepared, path, from](Workspace& w) {
      const std::size_t points = prepared->document.rig.points.size();
      w.replace_editor(std::move(*prepared), true);
      w.note("imported " + path + " with " + from + " as a new rig with " + std::to_string(points) +
             " control points (not saved yet)");
    };
  });
}

void Workspace::import_mesh(const std::string& path) {
  after_asking("importing " + file_name(path), [path](Workspace& w) { w.import_now(path); });
}

void Workspace::autorig() {
  const Rig& rig = state().rig();
  bool posed = false;
  for (const auto& joint : state().angles())
    for (const double a : joint) posed = posed || a != 0;
  if ((!rig.wrinkles.empty() || posed) && !dialogs.confirm) {
    std::string what = std::to_string(rig.wrinkles.size()) + " wrinkles and " + std::to_string(rig.points.size()) + " control points";
    if (posed) what += ", and the pose goes back to rest";
    dialogs.confirm = Confirmation{"Auto-rig replaces the rig's " + what + ".\nReplace them? (Edit > Undo brings them back.)",
                                   "Replace", [](Workspace& w) { w.autorig_now(); }};
    return;
  }
  autorig_now();
}

void Workspace::answer_confirmation(bool yes) {
  if (!dialogs.confirm) return;
  const Confirmation asked = std::move(*dialogs.confirm);
  dialogs.confirm.reset();
  if (yes) asked.then(*this);
  else note("cancelled");
}

void Workspace::autorig_now() {
  replace_in_background("auto-rig", "placing control points", [](editor::RigDocument d, const Report& report) {
    AutorigOptions options;
    options.progress = report;  // the auto-rig's own stages ("wrinkle lines", ...) in the progress modal
    return editor::autorigged(std::move(d), std::nullopt, options);
  });
}

void Workspace::morph(MorphParameters parameters) {
  replace_in_background("morph", "moving the control points and the skin", [parameters = std::move(parameters)](editor::RigDocument d, const Report&) {
    return editor::morphed(std::move(d), parameters);
  });
}

void Workspace::replace_in_background(std::string name, std::string stage,
                                      std::function<editor::RigDocument(editor::RigDocument, const Report&)> make) {
  const int threads = options_.threads;
  start_work(name, [document = state().document(), name, stage, make = std::move(make), threads](WorkProgress& progress) mutable -> Action {
    progress.set(stage, 0.1);
    // `make`'s progress (0 to 1) moves the bar from 0.1 to 0.4, its stage named after `stage`.
    const Report report = [&progress, &stage](double done, const std::string& what) {
      progress.set(stage + ": " + what, 0.1 + 0.3 * std::clamp(done, 0.0, 1.0));
    };
    auto prepared = frozen(make(std::move(document), report), threads, progress, 0.4);
    return [prepared, name](Workspace& w) { w.edit(editor::replace_document(name, std::move(*prepared)), EditKind::rest); };
  });
}

void Workspace::start_work(std::string title, BackgroundWork::Job job) {
  work_->start(std::move(title), std::move(job));
  dialogs.working = true;
  note(work_->title() + "...");
}

void Workspace::open_rig(const std::string& path) {
  after_asking("opening " + file_name(path), [path](Workspace& w) { w.open_now(path, false); });
}

void Workspace::recover() {
  if (!dialogs.recovery) return;
  const RecoveryOffer offer = *dialogs.recovery;
  dialogs.recovery.reset();
  open_now(offer.rig_path, true);
}

void Workspace::decline_recovery() {
  if (dialogs.recovery) note("kept " + dialogs.recovery->rig_path + "; the autosave stays until the next save");
  dialogs.recovery.reset();
}

void Workspace::export_posed_obj(const std::string& path) {
  Mesh posed = state().mesh();
  posed.positions = state().skin();
  posed.normals.clear();  // the rest normals do not fit the posed skin
  posed.normal_triangles.clear();
  write_mesh(path, posed);
  note("exported the posed skin to " + path);
}

void Workspace::export_gltf(const std::string& path) {
  RigExportOptions options;
  options.influences = dialogs.gltf_export.influences;
  options.correctives = dialogs.gltf_export.correctives;
  const double mm_per_unit = 10 * centimetres_per_unit(state().rig().units);
  options.scale = (dialogs.gltf_export.metres ? 0.01 : 1.0) * mm_per_unit / 10;
  if (!animation.tracks.empty()) options.animations.push_back({stem_of(state().document().path), animation});  // the timeline's
  start_work("export " + file_name(path), [rig = state().rig(), mesh = state().mesh(), path, options, mm_per_unit](WorkProgress& progress) mutable -> Action {
    options.progress = [&progress](double fraction, const std::string& stage) { progress.set(stage, fraction); };
    const RigExportResult result = export_rig_gltf(rig, mesh, path, options);
    const BakeReport& r = result.bake.report;
    char text[256];
    std::snprintf(text, sizeof text, "exported %s (%d animation%s): error against the DFFD (mean / worst, mm) LBS %.3f / %.3f, with %zu correctives %.3f / %.3f",
                  path.c_str(), result.animations, result.animations == 1 ? "" : "s", r.fitted.mean * mm_per_unit, r.fitted.worst * mm_per_unit, result.bake.skin.correctives.size(),
                  r.corrected.mean * mm_per_unit, r.corrected.worst * mm_per_unit);
    return [status = std::string(text)](Workspace& w) { w.note(status); };
  });
}

void Workspace::save_pose(const std::string& path) {
  handrig::save_pose(path, state().rig().pose.value_or(PoseAngles{}));
  note("saved the pose to " + path);
}

void Workspace::load_pose(const std::string& path) {
  edit(editor::set_pose(read_pose(path, state().rig().skeleton)), EditKind::pose);  // read_pose names the file in its errors
  note("loaded the pose " + path);
}

void Workspace::request_screenshot(const std::string& path) { screenshot_request_ = path; }

std::optional<std::string> Workspace::take_screenshot_request() {
  std::optional<std::string> request;
  request.swap(screenshot_request_);
  return request;
}

std::string Workspace::next_screenshot_path() const {
  const std::string& rig = state().document().path;
  const fs::path folder = rig.empty() ? fs::current_path() : fs::absolute(rig).parent_path();
  for (int n = 1;; ++n) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "-shot-%03d.png", n);
    const fs::path path = folder / (stem_of(rig) + suffix);
    if (!fs::exists(path)) return path.string();
  }
}

void Workspace::show_file_dialog(FilePurpose purpose) {
  const std::string& rig = state().document().path;
  FileDialog dialog{purpose, rig.empty() ? fs::current_path().string() : fs::absolute(rig).parent_path().string(), ""};
  switch (purpose) {
    case FilePurpose::open_rig: break;
    case FilePurpose::import_mesh: break;
    case FilePurpose::save_rig_as: dialog.name = rig.empty() ? "untitled.rig.json" : file_name(rig); break;
    case FilePurpose::export_posed_obj: dialog.name = stem_of(rig) + "-posed.obj"; break;
    case FilePurpose::export_gltf: dialog.name = stem_of(rig) + ".glb"; break;
    case FilePurpose::screenshot: dialog.name = fs::path(next_screenshot_path()).filename().string(); break;
    case FilePurpose::load_pose: break;
    case FilePurpose::save_pose: dialog.name = stem_of(rig) + ".pose.json"; break;
  }
  dialogs.file = dialog;
}

void Workspace::choose_file(const std::string& path) {
  if (!dialogs.file) return;
  dialogs.file->confirmed = false;
  const FilePurpose purpose = dialogs.file->purpose;
  if (path.empty()) throw InputError("choose a file name first");
  dialogs.file.reset();
  switch (purpose) {
    case FilePurpose::open_rig: return open_rig(path);
    case FilePurpose::import_mesh: return import_mesh(path);
    case FilePurpose::save_rig_as: return save_as(path);
    case FilePurpose::export_posed_obj: return export_posed_obj(path);
    case FilePurpose::export_gltf: return export_gltf(path);
    case FilePurpose::screenshot: return request_screenshot(path);
    case FilePurpose::load_pose: return load_pose(path);
    case FilePurpose::save_pose: return save_pose(path);
  }
}

void Workspace::after_asking(std::string what, std::function<void(Workspace&)> then) {
  if (!editor_->dirty()) return then(*this);
  dialogs.unsaved = UnsavedChangesQuestion{std::move(what), std::move(then)};
}

void Workspace::request_quit() {
  after_asking("quitting", [](Workspace& w) { w.quitting_ = true; });
}

void Workspace::answer_unsaved(UnsavedAnswer answer) {
  if (!dialogs.unsaved) return;
  const UnsavedChangesQuestion question = std::move(*dialogs.unsaved);
  dialogs.unsaved.reset();
  if (answer == UnsavedAnswer::cancel) {
    note("cancelled " + question.what);
    return;
  }
  if (answer == UnsavedAnswer::save) {
    if (state().document().path.empty()) return show_file_dialog(FilePurpose::save_rig_as);
    save();
  }
  question.then(*this);
}

void Workspace::fail(std::string message) { dialogs.error = std::move(message); }

std::string Workspace::title() const {
  return "handrig \xE2\x80\x94 " + file_name(state().document().path) + (editor_->dirty() ? " *" : "");
}

void Workspace::tick() {
  if (std::optional<Action> finished = work_->take_finished()) {
    dialogs.working = false;
    const std::string title = work_->title();
    note(title + ": done");
    try {
      (*finished)(*this);
    } catch (const std::exception& e) {
      warn(title + " failed: " + e.what());
      throw;
    }
  } else if (work_->busy()) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, " (%.1f s)", work_->seconds());
    note(work_->title() + ": " + work_->progress().stage + seconds);
  }
  if (const auto saved = editor_->tick()) note(*saved);
}

void Workspace::key_here(bool all) {
  const Skeleton& skeleton = state().rig().skeleton;
  std::vector<int> joints;
  if (!all && state().selection.joint)
    if (const auto j = skeleton.find(*state().selection.joint)) joints.push_back(*j);
  const int keyed = editor::key_pose(animation, skeleton, state().angles(), joints, animation_time, key_interpolation);
  char at[32];
  std::snprintf(at, sizeof at, "%.2f s", animation_time);
  note("keyed " + std::to_string(keyed) + " DOFs at " + at + (joints.empty() ? " (all joints)" : " (" + *state().selection.joint + ")"));
}

void Workspace::delete_keys_here() {
  const int deleted = editor::delete_keys_at(animation, animation_time);
  note(deleted ? "deleted " + std::to_string(deleted) + " keys" : "no keys at the cursor");
}

void Workspace::move_keys(double from, double to) {
  const int moved = editor::move_keys_at(animation, from, to);
  animation_time = to;
  note("moved " + std::to_string(moved) + " keys");
}

void Workspace::scrub(double time) {
  animation_time = std::max(0.0, time);
  if (animation.tracks.empty()) return;
  PoseAngles pose = editor::pose_of(state().rig().skeleton, state().angles());
  for (const auto& [joint, dofs] : sample_animation(animation, animation_time))
    for (const auto& [dof, angle] : dofs) pose[joint][dof] = angle;
  drag(editor::set_pose(std::move(pose), "play animation", "animation"), EditKind::pose);
}

void Workspace::toggle_play() {
  if (animation.tracks.empty()) return note("no keys to play: pose the hand and Key it first");
  playing = !playing;
  if (playing && animation_time >= animation_duration(animation)) animation_time = 0;
  if (!playing) end_drag();
  note(playing ? "playing" : "paused");
}

void Workspace::advance(double seconds) {
  if (!playing) return;
  const double duration = animation_duration(animation);
  double t = animation_time + seconds;
  if (t > duration) {
    if (looping && duration > 0) t = std::fmod(t, duration);
    else {
      t = duration;
      playing = false;
    }
  }
  scrub(t);
  if (!playing) end_drag();
}

void Workspace::save_animation() {
  const std::string path = editor::animation_path_for(state().document().path);
  if (path.empty()) throw InputError("save the rig first: its animation is kept beside it");
  handrig::save_animation(path, animation);
  note("saved the animation to " + path);
}

void Workspace::check_range_of_motion(int steps) {
  const int threads = options_.threads;
  start_work("range of motion", [document = state().document(), steps, threads](WorkProgress& progress) -> Action {
    progress.set("freezing a copy of the rig", 0.05);
    const RigDeformer rig(document.rig, document.mesh.positions, threads);
    progress.set("turning each DOF through its limits", 0.3);
    std::vector<editor::MotionStep> all =
        editor::range_of_motion(document.mesh, rig, steps, [&](double f) { progress.set("turning each DOF through its limits", 0.3 + 0.7 * f); });
    std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.turned_over > b.turned_over; });
    if (all.size() > kWorstMotionKept) all.resize(kWorstMotionKept);
    const std::size_t faces = document.mesh.triangles.size();
    return [all, faces](Workspace& w) {
      w.worst_motion = all;
      if (all.empty()) return w.note("range of motion: no DOFs");
      char text[160];
      std::snprintf(text, sizeof text, "range of motion: worst %s.%s at %.1f deg, %d of %zu faces turned over (Pose > Range of motion)",
                    all[0].joint.c_str(), all[0].dof.c_str(), all[0].angle, all[0].turned_over, faces);
      w.note(text);
    };
  });
}

void Workspace::load_user_settings(const std::string& path) {
  settings_path = path;
  settings = read_user_settings(path);
  display = settings.display;
  display.show_rest = false;
  panel_sizes = settings.panels;
  editor_->set_orthographic(settings.orthographic);
  if (settings.view) set_view(*settings.view);
}

void Workspace::keep_user_settings(const std::string& recent) {
  if (settings_path.empty()) return;
  settings.display = display;
  settings.view = state().view.named_view;
  settings.orthographic = state().view.camera.orthographic;
  settings.panels = panel_sizes;
  if (!recent.empty()) add_recent(settings, recent);
  try {
    save_user_settings(settings_path, settings);
  } catch (const std::exception& e) {
    warn(std::string("the settings were not kept: ") + e.what());
  }
}

void Workspace::load_animation_or_warn() {
  try {
    load_animation_beside();
  } catch (const std::exception& e) {
    warn(std::string("the animation was not loaded: ") + e.what());
  }
}

void Workspace::load_animation_beside() {
  animation = {};
  animation_time = 0;
  playing = false;
  const std::string path = editor::animation_path_for(state().document().path);
  if (!path.empty() && fs::exists(path)) animation = read_animation(path, &state().rig().skeleton);
  if (!animation.tracks.empty()) timeline_shown = true;
}

void Workspace::keep_animation_beside() {
  const std::string path = editor::animation_path_for(state().document().path);
  if (!path.empty() && (!animation.tracks.empty() || fs::exists(path))) handrig::save_animation(path, animation);
}

}  // namespace handrig::ui
