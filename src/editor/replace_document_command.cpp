#include "editor/replace_document_command.h"

#include <utility>

namespace handrig::editor {

ReplaceDocumentCommand::ReplaceDocumentCommand(std::string name, DocumentFunction make)
    : name_(std::move(name)), make_(std::move(make)) {}

void ReplaceDocumentCommand::exchange(EditorState& state) {
  state.swap_document(other_);
  std::swap(state.selection, other_selection_);
  state.pick.reset();
}

std::string ReplaceDocumentCommand::apply(EditorState& state) {
  if (!made_) {
    other_ = make_(state);
    made_ = true;
    make_ = nullptr;
  }
  exchange(state);
  return {};
}

void ReplaceDocumentCommand::revert(EditorState& state) { exchange(state); }

std::unique_ptr<Command> replace_document(std::string name, RigDocument next) {
  return std::make_unique<ReplaceDocumentCommand>(std::move(name),
                                                  [next = std::move(next)](const EditorState&) { return next; });
}

std::unique_ptr<Command> replace_document(std::string name, DocumentFunction make) {
  return std::make_unique<ReplaceDocumentCommand>(std::move(name), std::move(make));
}

}  // namespace handrig::editor
