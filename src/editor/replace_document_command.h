#pragma once
// The command that replaces the whole rig and mesh at once — where auto-rig, morphology and an
// imported mesh plug in (rig_commands.h): a function computes the new RigDocument from the state on
// the first apply() and it is frozen then, or it comes prepared (frozen on the window's worker
// thread). The step holds the other document whole with its frozen deformer, so undo and redo
// swap them back without a freeze and give the skin back bit for bit.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "editor/command.h"
#include "editor/prepared_document.h"

namespace handrig::editor {

/// Computes the document that replaces the current one, or throws InputError.
using DocumentFunction = std::function<RigDocument(const EditorState&)>;

class ReplaceDocumentCommand : public Command {
 public:
  /// `name` is the step's name ("auto-rig", "morph"). The new document keeps the current one's
  /// path when applied (only rig, mesh and mesh file are exchanged).
  ReplaceDocumentCommand(std::string name, DocumentFunction make);
  /// Replaces the document by `next`, frozen already.
  ReplaceDocumentCommand(std::string name, PreparedDocument next);

  std::string name() const override { return name_; }
  std::string apply(EditorState& state) override;
  void revert(EditorState& state) override;

 private:
  void exchange(EditorState& state);

  std::string name_;
  DocumentFunction make_;
  std::optional<PreparedDocument> other_;
  Selection other_selection_;
};

/// Replaces the document by `next` as one undo step.
std::unique_ptr<Command> replace_document(std::string name, RigDocument next);
/// Replaces the document by what `make` computes from the state, as one undo step.
std::unique_ptr<Command> replace_document(std::string name, DocumentFunction make);
/// Replaces the document by `next` (prepare_document) as one undo step.
std::unique_ptr<Command> replace_document(std::string name, PreparedDocument next);

}  // namespace handrig::editor
