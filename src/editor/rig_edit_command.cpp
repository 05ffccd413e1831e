#include "editor/rig_edit_command.h"

#include <stdexcept>

namespace handrig::editor {

RigEditCommand::RigEditCommand(std::string name, RigEditFunction edit, std::string merge_key)
    : name_(std::move(name)), edit_(std::move(edit)), merge_key_(std::move(merge_key)) {}

std::string RigEditCommand::apply(EditorState& state) {
  if (!recorded_) {
    RigEdit edit = edit_(state);
    RigDelta delta = RigDelta::between(state.rig(), edit.rig);
    frozen_ = state.change_rig(std::move(edit.rig), delta.point_edits(true));
    delta_ = std::move(delta);
    selection_before_ = state.selection;
    selection_after_ = std::move(edit.selection);
    note_ = std::move(edit.note);
    recorded_ = true;
  } else {
    state.replay_rig(delta_.apply(state.rig()), delta_.point_edits(true), frozen_, false);
  }
  state.selection = selection_after_;
  return note_;
}

void RigEditCommand::revert(EditorState& state) {
  state.replay_rig(delta_.revert(state.rig()), delta_.point_edits(false), frozen_, true);
  state.selection = selection_before_;
}

bool RigEditCommand::changed() const { return !delta_.empty() || !(selection_before_ == selection_after_); }

void RigEditCommand::absorb(Command& next, const EditorState& state) {
  auto* other = dynamic_cast<RigEditCommand*>(&next);
  if (!other) throw std::logic_error("RigEditCommand::absorb: " + next.name() + " is not a rig edit");
  const Rig between = other->delta_.revert(state.rig());
  delta_ = RigDelta::between(delta_.revert(between), state.rig());
  frozen_ = state.deformer().merged(frozen_, other->frozen_);
  selection_after_ = other->selection_after_;
  note_ = other->note_;
}

std::unique_ptr<Command> rig_edit(std::string name, RigEditFunction edit, std::string merge_key) {
  return std::make_unique<RigEditCommand>(std::move(name), std::move(edit), std::move(merge_key));
}

}  // namespace handrig::editor
