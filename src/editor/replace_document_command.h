#pragma once
// The command that replaces the whole rig and mesh at once — where auto-rig and morphology plug
// in (rig_commands.h): a function computes the new RigDocument from the state on the first
// apply(). Undo swaps the old document back, redo the new one (a full freeze each way); the step
// holds the other document whole.
#include <functional>
#include <memory>
#include <string>

#include "editor/command.h"

namespace handrig::editor {

/// Computes the document that replaces the current one, or throws InputError.
using DocumentFunction = std::function<RigDocument(const EditorState&)>;

class ReplaceDocumentCommand : public Command {
 public:
  /// `name` is the step's name ("auto-rig", "morph"). The new document keeps the current one's
  /// path when applied (only rig, mesh and mesh file are exchanged).
  ReplaceDocumentCommand(std::string name, DocumentFunction make);

  std::string name() const override { return name_; }
  std::string apply(EditorState& state) override;
  void revert(EditorState& state) override;

 private:
  void exchange(EditorState& state);

  std::string name_;
  DocumentFunction make_;
  bool made_ = false;
  RigDocument other_;
  Selection other_selection_;
};

/// Replaces the document by `next` as one undo step.
std::unique_ptr<Command> replace_document(std::string name, RigDocument next);
/// Replaces the document by what `make` computes from the state, as one undo step.
std::unique_ptr<Command> replace_document(std::string name, DocumentFunction make);

}  // namespace handrig::editor
