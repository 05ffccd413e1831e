#include "ui/workspace.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "dffd/error.h"
#include "editor/document_files.h"
#include "editor/import_document.h"
#include "editor/rig_export.h"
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
  Workspace workspace(editor::Editor(editor::open_document(path), options), options);
  if (const auto autosave = editor::newer_autosave(path)) workspace.dialogs.recovery = RecoveryOffer{path, *autosave};
  return workspace;
}

Workspace::Workspace(editor::Editor editor, editor::EditorOptions options)
    : options_(options), editor_(std::make_unique<editor::Editor>(std::move(editor))) {
  status_ = "opened " + file_name(state().document().path);
}

void Workspace::timed(std::unique_ptr<editor::Command> command, EditKind kind, bool drag) {
  const auto start = std::chrono::steady_clock::now();
  const std::string note = drag ? editor_->drag(std::move(command)) : editor_->execute(std::move(command));
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  (kind == EditKind::rest ? timings.freeze_ms : timings.deform_ms) = ms;
  if (!note.empty()) status_ = note;
}

void Workspace::edit(std::unique_ptr<editor::Command> command, EditKind kind) {
  const std::string name = command->name();
  status_ = name;
  timed(std::move(command), kind, false);
}

void Workspace::drag(std::unique_ptr<editor::Command> command, EditKind kind) {
  status_ = command->name();
  timed(std::move(command), kind, true);
}

void Workspace::end_drag() { editor_->end_drag(); }
void Workspace::undo() { status_ = "undid " + editor_->undo(); }
void Workspace::redo() { status_ = "redid " + editor_->redo(); }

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
  status_ = view::to_string(view) + " view";
}

void Workspace::frame_all() { editor_->set_camera(framed_all(state(), free_fraction)); }

void Workspace::save() {
  if (state().document().path.empty()) return show_file_dialog(FilePurpose::save_rig_as);
  editor_->save();
  status_ = "saved " + state().document().path;
}

void Workspace::save_as(const std::string& path) {
  editor_->save_as(path);
  status_ = "saved " + path;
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
    auto prepared = frozen(std::move(document), threads, progress, 0.3);
    return [prepared, path, recover](Workspace& w) {
      w.replace_editor(std::move(*prepared), recover);
      if (recover) {
        w.status_ = "recovered " + editor::autosave_path(path) + " (not saved yet)";
      } else {
        w.status_ = "opened " + path;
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
      w.status_ = "imported " + path + " with " + from + " as a new rig with " + std::to_string(points) +
                  " control points (not saved yet)";
    };
  });
}

void Workspace::import_mesh(const std::string& path) {
  after_asking("importing " + file_name(path), [path](Workspace& w) { w.import_now(path); });
}

void Workspace::autorig() {
  replace_in_background("auto-rig", "placing control points", [](editor::RigDocument d) { return editor::autorigged(std::move(d)); });
}

void Workspace::morph(MorphParameters parameters) {
  replace_in_background("morph", "moving the control points and the skin", [parameters = std::move(parameters)](editor::RigDocument d) {
    return editor::morphed(std::move(d), parameters);
  });
}

void Workspace::replace_in_background(std::string name, std::string stage,
                                      std::function<editor::RigDocument(editor::RigDocument)> make) {
  const int threads = options_.threads;
  start_work(name, [document = state().document(), name, stage, make = std::move(make), threads](WorkProgress& progress) mutable -> Action {
    progress.set(stage, 0.1);
    auto prepared = frozen(make(std::move(document)), threads, progress, 0.4);
    return [prepared, name](Workspace& w) { w.edit(editor::replace_document(name, std::move(*prepared)), EditKind::rest); };
  });
}

void Workspace::start_work(std::string title, BackgroundWork::Job job) {
  work_->start(std::move(title), std::move(job));
  dialogs.working = true;
  status_ = work_->title() + "...";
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
  if (dialogs.recovery) status_ = "kept " + dialogs.recovery->rig_path + "; the autosave stays until the next save";
  dialogs.recovery.reset();
}

void Workspace::export_posed_obj(const std::string& path) {
  Mesh posed = state().mesh();
  posed.positions = state().skin();
  posed.normals.clear();  // the rest normals do not fit the posed skin
  posed.normal_triangles.clear();
  write_mesh(path, posed);
  status_ = "exported the posed skin to " + path;
}

void Workspace::export_gltf(const std::string& path) {
  RigExportOptions options;
  options.influences = dialogs.gltf_export.influences;
  options.correctives = dialogs.gltf_export.correctives;
  options.scale = dialogs.gltf_export.metres ? 0.01 : 1.0;
  start_work("export " + file_name(path), [rig = state().rig(), mesh = state().mesh(), path, options](WorkProgress& progress) mutable -> Action {
    options.progress = [&progress](double fraction, const std::string& stage) { progress.set(stage, fraction); };
    const RigExportResult result = export_rig_gltf(rig, mesh, path, options);
    const BakeReport& r = result.bake.report;
    char text[256];
    std::snprintf(text, sizeof text, "exported %s: error against the DFFD (mean / worst, mm) LBS %.3f / %.3f, with %zu correctives %.3f / %.3f",
                  path.c_str(), r.fitted.mean * 10, r.fitted.worst * 10, result.bake.skin.correctives.size(), r.corrected.mean * 10,
                  r.corrected.worst * 10);
    return [status = std::string(text)](Workspace& w) { w.note(status); };
  });
}

void Workspace::save_pose(const std::string& path) {
  handrig::save_pose(path, state().rig().pose.value_or(PoseAngles{}));
  status_ = "saved the pose to " + path;
}

void Workspace::load_pose(const std::string& path) {
  edit(editor::set_pose(read_pose(path, state().rig().skeleton)), EditKind::pose);  // read_pose names the file in its errors
  status_ = "loaded the pose " + path;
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
    status_ = "cancelled " + question.what;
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
    status_ = work_->title() + ": done";
    (*finished)(*this);
  } else if (work_->busy()) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, " (%.1f s)", work_->seconds());
    status_ = work_->title() + ": " + work_->progress().stage + seconds;
  }
  if (const auto note = editor_->tick()) status_ = *note;
}

}  // namespace handrig::ui
