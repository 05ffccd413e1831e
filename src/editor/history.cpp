#include "editor/history.h"

namespace handrig::editor {

void History::push(std::unique_ptr<Command> command, bool drag) {
  seal();
  undo_.push_back({std::move(command), next_serial_++, drag});
  redo_.clear();
}

Command* History::merge_target(const Command& command) const {
  if (undo_.empty() || !undo_.back().open) return nullptr;
  const std::string key = command.merge_key();
  if (key.empty() || undo_.back().command->merge_key() != key) return nullptr;
  return undo_.back().command.get();
}

void History::merged() {
  undo_.back().serial = next_serial_++;
  redo_.clear();
}

void History::seal() {
  if (!undo_.empty()) undo_.back().open = false;
}

void History::undone() {
  seal();
  redo_.push_back(std::move(undo_.back()));
  undo_.pop_back();
}

void History::redone() {
  undo_.push_back(std::move(redo_.back()));
  redo_.pop_back();
  undo_.back().open = false;
}

}  // namespace handrig::editor
