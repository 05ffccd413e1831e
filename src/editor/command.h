#pragma once
// One undoable edit of the editor's document. The Editor applies a command, keeps it as an undo
// step, and calls revert() and apply() again for undo and redo.
#include <string>

#include "editor/editor_state.h"

namespace handrig::editor {

class Command {
 public:
  virtual ~Command() = default;

  /// What the step is called in the Edit menu and in messages, e.g. "spawn constraint point".
  virtual std::string name() const = 0;
  /// Does the edit, the first time or again after revert() (redo: exactly the same result).
  /// Throws InputError with a message the user can act on when the edit is impossible; the state
  /// is then unchanged. Returns a note for the user (e.g. the id of a new point), or "".
  virtual std::string apply(EditorState& state) = 0;
  /// Undoes the last apply(). The state is as that apply() left it.
  virtual void revert(EditorState& state) = 0;
  /// False when the last apply() changed nothing: the Editor keeps no undo step for it.
  virtual bool changed() const { return true; }

  /// Drags: consecutive commands with the same non-empty key in one drag merge into one step.
  virtual std::string merge_key() const { return {}; }
  /// Makes this step also cover `next`, a command with the same merge key applied right after
  /// this one: it then goes from this step's before to `next`'s after. `state` is as `next` left it.
  virtual void absorb(Command& next, const EditorState& state) { (void)next, (void)state; }
};

}  // namespace handrig::editor
