#pragma once
// The editor window's model, without GL or ImGui: the Editor being edited plus what only the
// window has — display toggles, dialogs, the status line, edit timings, quit and screenshot
// requests. Panels read it and queue actions on it (actions.h), the input mapping drives it; the
// window applies both and shows any exception in the error modal.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "editor/editor.h"
#include "editor/range_of_motion.h"
#include "rig/animation.h"
#include "rig/morphology.h"
#include "ui/background_work.h"
#include "ui/dialog_state.h"
#include "ui/display_settings.h"
#include "ui/panel_layout.h"
#include "ui/user_settings.h"

namespace handrig::ui {

/// A rest edit re-freezes (locally) and deforms; a pose edit only deforms.
enum class EditKind { rest, pose };

/// How long the last edits took, milliseconds (nullopt: none yet).
struct EditTimings {
  std::optional<double> freeze_ms;  ///< last rest edit: local re-freeze, posing and deform
  std::optional<double> deform_ms;  ///< last pose edit: posing and deform
};

/// The answers to "save the changes first?".
enum class UnsavedAnswer { save, discard, cancel };

class Workspace {
 public:
  /// Opens the rig file `path` (throws InputError for a bad rig or mesh); when it has a newer
  /// autosave, the recovery offer is open.
  static Workspace open(const std::string& path, editor::EditorOptions options = {});
  Workspace(editor::Editor editor, editor::EditorOptions options);

  editor::Editor& editor() { return *editor_; }
  const editor::Editor& editor() const { return *editor_; }
  const editor::EditorState& state() const { return editor_->state(); }

  // --- edits: InputError for an impossible one, which changes nothing -------------------------
  void edit(std::unique_ptr<editor::Command> command, EditKind kind);
  /// One frame of a drag (editor::Editor::drag: merges into one undo step until end_drag()).
  void drag(std::unique_ptr<editor::Command> command, EditKind kind);
  void end_drag();
  void undo();
  void redo();

  // --- view ---------------------------------------------------------------------------------
  /// The window's framebuffer size, given every frame: the first call frames the skin in the free
  /// middle; later ones keep the camera, and change nothing while the size stays.
  void set_viewport(view::Viewport viewport);
  void set_view(view::NamedView view);
  /// Parallel projection on or off (the status line says which).
  void toggle_orthographic();
  void frame_all();
  /// Frames the selection (framed_selection); everything when nothing is selected.
  void frame_selected();
  /// The fraction of the viewport's width the side panels leave free (for framing).
  double free_fraction = 1.0;
  /// The panels' sizes as the user dragged them (kept per user) and the side columns' height
  /// (the window sets it each frame).
  PanelSizes panel_sizes;
  float panel_column = 0;

  // --- long work: on a worker thread, its progress in a modal; the result applies when done -----
  /// Auto-rig of the rest mesh with the rig's skeleton, as one undo step. When the rig has
  /// wrinkles or a pose other than rest (work auto-rig replaces), asks first (dialogs.confirm).
  void autorig();
  /// The answer to dialogs.confirm: yes runs what it asked about; either closes it.
  void answer_confirmation(bool yes);
  /// Morphology (a new rest hand) with `parameters`, as one undo step.
  void morph(MorphParameters parameters);
  /// A new, unsaved rig from a mesh file (OBJ, PLY, OFF, STL): the default hand skeleton fitted
  /// to it (scale and orientation from its principal axes and fingertips), then auto-rigged. Asks
  /// first when there are unsaved changes; a mesh the skeleton cannot be fitted to is an error.
  void import_mesh(const std::string& path);
  const BackgroundWork& work() const { return *work_; }
  /// Called on the worker thread whenever long work finishes (BackgroundWork::set_wake).
  void set_wake(std::function<void()> wake) { work_->set_wake(std::move(wake)); }

  // --- files --------------------------------------------------------------------------------
  /// Saves to the rig's path (the Save As dialog when it has none), and the timeline's keys
  /// beside it (keep_animation_beside).
  void save();
  void save_as(const std::string& path);
  /// Opens another rig (on the worker thread), asking first when there are unsaved changes;
  /// offers a newer autosave.
  void open_rig(const std::string& path);
  /// The recovery offer's answers: load the autosave (unsaved), or keep the file as opened.
  void recover();
  void decline_recovery();
  void export_posed_obj(const std::string& path);
  /// The rig for engines (glTF 2.0 with fitted LBS weights and correctives, editor/rig_export.h)
  /// with the options in dialogs.gltf_export, baked on the worker; the status line then gives the
  /// error against the DFFD.
  void export_gltf(const std::string& path);
  /// Pose files (handrig-pose): the current pose written out, or one read in as one undo step.
  void save_pose(const std::string& path);
  void load_pose(const std::string& path);
  /// A screenshot of the window is wanted at `path` (the window takes it after drawing).
  void request_screenshot(const std::string& path);
  std::optional<std::string> take_screenshot_request();
  /// NAME-shot-NNN.png beside the rig (in the current folder when it has no path), the first
  /// number not taken.
  std::string next_screenshot_path() const;
  void show_file_dialog(FilePurpose purpose);
  /// The file dialog's choice: does what it was opened for, and closes it.
  void choose_file(const std::string& path);

  /// Quit (Ctrl+Q, the window's close button): asks first when there are unsaved changes.
  void request_quit();
  bool quitting() const { return quitting_; }
  void answer_unsaved(UnsavedAnswer answer);

  // --- messages -----------------------------------------------------------------------------
  void note(std::string text) {
    status_ = std::move(text);
    status_is_error_ = false;
  }
  /// A problem that needs no answer (a click that could not do what it meant): the status line,
  /// marked as an error, instead of a modal.
  void warn(std::string text) {
    status_ = std::move(text);
    status_is_error_ = true;
  }
  const std::string& status() const { return status_; }
  bool status_is_error() const { return status_is_error_; }
  /// Shows `message` in the error modal.
  void fail(std::string message);
  /// "handrig — NAME", with " *" when there are unsaved changes.
  std::string title() const;
  /// Applies finished long work (its error, if any, propagates), shows the progress of running
  /// work in the status line, and autosaves when due (Editor::tick); notes what it did.
  void tick();

  // --- animation: the timeline's keys, kept beside the rig as NAME.anim.json ---------------
  // Keys are no undo steps; the poses they give are (scrubbing and playback merge into one).
  Animation animation;
  double animation_time = 0;  ///< seconds, where the timeline's cursor is
  bool timeline_shown = false;  ///< the Timeline window (T, View > Timeline; shown when a rig opens with keys)
  bool playing = false;
  bool looping = true;
  Interpolation key_interpolation = Interpolation::Smooth;
  /// Keys the selected joint's DOFs (every joint's when `all` or none is selected) at the cursor.
  void key_here(bool all);
  void delete_keys_here();
  /// Moves the keys at `from` to `to` (editor::move_keys_at) and the cursor with them.
  void move_keys(double from, double to);
  /// The cursor to `time` (>= 0), the hand posed as the animation is there (a drag step: call
  /// end_drag() when the scrub ends).
  void scrub(double time);
  void toggle_play();
  /// Playback: the cursor `seconds` on (looping to 0 past the last key, or stopping there).
  void advance(double seconds);
  void save_animation();
  /// The keys beside the rig as saving the rig leaves them (save, save_as): written when there
  /// are keys, or a file there to bring up to date.
  void keep_animation_beside();
  /// Reads NAME.anim.json beside the rig when there is one (else an empty animation).
  void load_animation_beside();
  /// The same, a bad file a warning in the status line (the rig opens anyway).
  void load_animation_or_warn();

  // --- per user (user_settings.h): display, view, recent rigs; "" path: nothing kept ---------
  std::string settings_path;
  UserSettings settings;
  /// Reads the settings at `path` and applies the display toggles and the view.
  void load_user_settings(const std::string& path);
  /// Records the display, the view and (when given) `recent` as the newest rig, and writes the
  /// file; a failure is a warning in the status line.
  void keep_user_settings(const std::string& recent = {});

  // --- range of motion (editor/range_of_motion.h), on the worker ------------------------------
  /// Turns each DOF through its limits (`steps` steps) and keeps the worst steps, worst first.
  void check_range_of_motion(int steps = 8);
  std::vector<editor::MotionStep> worst_motion;
  static constexpr std::size_t kWorstMotionKept = 8;

  /// The pose library's folder (assets/poses beside the bundled rig; "" for none).
  std::string pose_library;

  DisplaySettings display;
  Dialogs dialogs;
  EditTimings timings;

 private:
  void timed(std::unique_ptr<editor::Command> command, EditKind kind, bool drag);
  void replace_editor(editor::PreparedDocument document, bool recovered);
  void open_now(const std::string& path, bool recover);
  void import_now(const std::string& path);
  void autorig_now();
  /// What long work says of its progress: the fraction done in [0, 1] and the stage's name.
  using Report = std::function<void(double, const std::string&)>;
  /// Replaces the document by `make` of a copy of it, computed and frozen on the worker, as the
  /// undo step `name`; `stage` is the progress shown while `make` runs, followed by the stage
  /// `make` reports (when it does) through its second argument.
  void replace_in_background(std::string name, std::string stage,
                             std::function<editor::RigDocument(editor::RigDocument, const Report&)> make);
  /// Runs `job` on the worker (BackgroundWork::start), the window's modal showing `title`.
  void start_work(std::string title, BackgroundWork::Job job);
  /// Runs `then` now, or after the unsaved-changes question when the rig is dirty.
  void after_asking(std::string what, std::function<void(Workspace&)> then);

  std::unique_ptr<BackgroundWork> work_ = std::make_unique<BackgroundWork>();  // stays put when the workspace moves
  editor::EditorOptions options_;
  std::unique_ptr<editor::Editor> editor_;
  std::string status_;
  bool status_is_error_ = false;
  std::optional<std::string> screenshot_request_;
  bool framed_ = false;
  bool quitting_ = false;
};

}  // namespace handrig::ui
