#pragma once
// The command most edits are: a function computes the next rig from the state, and the step keeps
// only the difference (RigDelta) and the selection before and after.
#include <functional>
#include <memory>
#include <string>

#include "editor/command.h"
#include "editor/rig_delta.h"

namespace handrig::editor {

/// What an edit function computes: the whole next rig, the selection after the edit, a note.
struct RigEdit {
  Rig rig;
  Selection selection;
  std::string note;
};

/// Computes an edit from the state, or throws InputError when it is impossible. Called once, on
/// the first apply(); undo and redo replay the recorded difference.
using RigEditFunction = std::function<RigEdit(const EditorState&)>;

class RigEditCommand : public Command {
 public:
  RigEditCommand(std::string name, RigEditFunction edit, std::string merge_key = {});

  std::string name() const override { return name_; }
  std::string apply(EditorState& state) override;
  void revert(EditorState& state) override;
  bool changed() const override;
  std::string merge_key() const override { return merge_key_; }
  void absorb(Command& next, const EditorState& state) override;

 private:
  std::string name_;
  RigEditFunction edit_;
  std::string merge_key_;
  bool recorded_ = false;
  RigDelta delta_;
  FrozenChange frozen_;  // what the first apply() re-froze, put back by undo and redo
  Selection selection_before_, selection_after_;
  std::string note_;
};

/// A RigEditCommand as a Command pointer.
std::unique_ptr<Command> rig_edit(std::string name, RigEditFunction edit, std::string merge_key = {});

}  // namespace handrig::editor
