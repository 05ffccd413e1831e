#pragma once
// The editor without its window: the state, the undo history, the view and selection, picking on
// the posed skin, saving and autosave. The window and the script runner drive it the same way:
// edits as Command objects through execute() (or drag() while a mouse button is down), everything
// else through the methods below. Errors are InputError with a message for the user; a refused
// edit changes nothing.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/clock.h"
#include "editor/command.h"
#include "editor/editor_state.h"
#include "editor/history.h"
#include "editor/spawn_placement.h"
#include "view/surface_picker.h"

namespace handrig::editor {

struct EditorOptions {
  int threads = 0;                   ///< for freezing; 0: all cores
  view::Viewport viewport{960, 720};  ///< initial viewport, pixels
  /// The clock autosave goes by; null: the steady clock. Must outlive the editor.
  const Clock* clock = nullptr;
  double autosave_delay_seconds = 60;  ///< unsaved changes this old are autosaved
  SpawnOffsets spawn;                  ///< default offsets of spawned points
  double point_pick_radius_px = 8;     ///< how near a click must be to select a point
};

class Editor {
 public:
  /// Edits `document` (freezes it: throws InputError for a rig DFFD cannot use). `recovered`: the
  /// document came from an autosave and differs from its file (the editor starts dirty).
  explicit Editor(RigDocument document, EditorOptions options = {}, bool recovered = false);
  /// The same for a document frozen already (prepare_document, e.g. on a worker thread).
  explicit Editor(PreparedDocument document, EditorOptions options = {}, bool recovered = false);
  ~Editor();
  Editor(Editor&&) noexcept;
  Editor& operator=(Editor&&) noexcept;

  const EditorState& state() const { return state_; }
  const EditorOptions& options() const { return options_; }

  // --- edits ---------------------------------------------------------------------------------
  /// Applies `command` as a new undo step (clearing the redo stack). Throws InputError, changing
  /// nothing, when the edit is impossible. Returns the command's note ("" for none). A command
  /// that changed nothing leaves no step.
  std::string execute(std::unique_ptr<Command> command);
  /// The same during a drag: merges into the previous step when that was a drag command with the
  /// same merge key (one joint, one set of points) and end_drag() has not been called since.
  std::string drag(std::unique_ptr<Command> command);
  /// The mouse button is up: the next drag starts a new step.
  void end_drag();

  bool can_undo() const { return history_.can_undo(); }
  bool can_redo() const { return history_.can_redo(); }
  std::size_t undo_depth() const { return history_.undo_depth(); }
  std::size_t redo_depth() const { return history_.redo_depth(); }
  /// Names of the steps undo() and redo() would take ("" when none), for the Edit menu.
  std::string undo_name() const;
  std::string redo_name() const;
  /// Undoes / redoes one step and returns its name; throws InputError when there is none.
  std::string undo();
  std::string redo();
  /// Unsaved changes: the document differs from the file it was opened from or saved to.
  bool dirty() const { return state_.dirty; }

  // --- view, selection, tool (no undo step) --------------------------------------------------
  /// A new viewport size (pixels, both > 0); re-frames the last named view.
  void set_viewport(view::Viewport viewport);
  /// Frames the posed skin from a named view.
  void set_view(view::NamedView view);
  /// Turns the camera about its target (degrees).
  void orbit(double dyaw_deg, double dpitch_deg);
  /// Replaces the camera (the window's orbit, pan and dolly), keeping the current projection.
  void set_camera(const view::Camera& camera);
  /// Parallel or perspective projection from now on (set_view and set_camera keep it).
  void set_orthographic(bool orthographic);
  void set_tool(Tool tool);
  void set_wrinkle_step(WrinkleStep step);

  /// Selects exactly these points, in this order; throws InputError for an unknown id.
  void select_points(const std::vector<int>& ids);
  /// Adds points to the selection (at its end; ids already selected stay where they are).
  void add_to_selection(const std::vector<int>& ids);
  /// The ids of the points whose posed positions project inside the pixel rectangle (any corners)
  /// and, unless `xray`, are visible from the camera (point_visible).
  std::vector<int> points_in_box(view::Pixel a, view::Pixel b, bool xray = false) const;
  /// Selects exactly points_in_box(a, b, xray).
  void select_in_box(view::Pixel a, view::Pixel b, bool xray = false);
  /// The rig's point `id` is not hidden by the posed skin: the ray from the eye to it meets the
  /// skin no nearer than it, less a tolerance of 0.5% of the skin's size (points on the skin count
  /// as visible from their own side). Throws InputError for an unknown id.
  bool point_visible(int id) const;
  /// Selects one wrinkle / one joint (throws InputError for an unknown name).
  void select_wrinkle(const std::string& name);
  void select_joint(const std::string& name);
  /// Clears the whole selection (points, wrinkle, joint).
  void clear_selection();

  // --- picking on the posed skin -------------------------------------------------------------
  /// Where the ray through `pixel` first meets the posed skin, or nullopt for a miss.
  std::optional<SkinPick> pick_skin(view::Pixel pixel) const;
  /// pick_skin() kept as the state's pick (which spawning uses); throws InputError for a miss.
  SkinPick pick(view::Pixel pixel);
  /// The control point (id) whose posed position projects nearest to `pixel`, within the pick
  /// radius, among the points visible from the camera unless `xray`; nullopt for none.
  std::optional<int> point_at(view::Pixel pixel, bool xray = false) const;

  // --- files ---------------------------------------------------------------------------------
  /// Saves to the document's path (keeping NAME.bak) and removes the autosave. Throws
  /// InputError when the document has no path yet or the write fails.
  void save();
  /// Saves to `path`, which becomes the document's path.
  void save_as(const std::string& path);
  /// Autosaves when unsaved changes are older than the autosave delay; the window calls it
  /// regularly, the editor after each edit. Returns a note when it wrote (or failed to write).
  std::optional<std::string> tick();

 private:
  std::string run(std::unique_ptr<Command> command, bool drag);
  void after_change();
  const Clock& clock() const;
  /// The picker on the current posed skin (built or updated on demand).
  const view::SurfacePicker& picker() const;
  bool visible_at(std::size_t index, double tolerance) const;
  double visibility_tolerance() const;

  EditorOptions options_;
  SteadyClock steady_clock_;
  EditorState state_;
  History history_;
  std::optional<double> unsaved_since_;  // clock time of the first change not yet (auto)saved
  std::uint64_t autosaved_position_ = 0;
  // Picking cache: the posed skin's ray tree, rebuilt when the skin changes.
  mutable std::unique_ptr<view::SurfacePicker> picker_;
  mutable std::uint64_t picker_skin_version_ = 0, picker_topology_version_ = 0;
};

}  // namespace handrig::editor
