#include "editor/replace_document_command.h"

#include <utility>

namespace handrig::editor {

ReplaceDocumentCommand::ReplaceDocumentCommand(std::string name, DocumentFunction make)
    : name_(std::move(name)), make_(std::move(make)) {}

ReplaceDocumentCommand::ReplaceDocumentCommand(std::string name, PreparedDocument next)
    : name_(std::move(name)), other_(std::move(next)) {}

void ReplaceDocumentCommand::exchange(EditorState& state) {
  state.swap_document(*other_);
  std::swap(state.selection, other_selection_);
  state.pick.reset();
}

std::string ReplaceDocumentCommand::apply(EditorState& state) {
  if (!other_) {
    RigDocument next = make_(state);
    other_ = prepare_document(std::move(next), state.threads());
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

std::unique_ptr<Command> replace_document(std::string name, PreparedDocument next) {
  return std::make_unique<ReplaceDocumentCommand>(std::move(name), std::move(next));
}

}  // namespace handrig::editor
