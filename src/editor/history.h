#pragma once
// The undo and redo stacks: unlimited depth, drag merging, and the step the file was saved at
// (for the dirty flag).
#include <cstdint>
#include <memory>
#include <vector>

#include "editor/command.h"

namespace handrig::editor {

class History {
 public:
  /// Records `command`, already applied, as a new step; clears the redo stack. `drag`: a later
  /// drag command with the same merge key may merge into it (until seal()).
  void push(std::unique_ptr<Command> command, bool drag);
  /// The top undo step when `command` (same non-empty merge key) may merge into it, else null.
  Command* merge_target(const Command& command) const;
  /// The top step now also covers a merged command: it gets a new identity (the saved file no
  /// longer matches it) and the redo stack is cleared.
  void merged();
  /// Ends the drag the top step belongs to: nothing merges into it any more.
  void seal();

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  std::size_t undo_depth() const { return undo_.size(); }
  std::size_t redo_depth() const { return redo_.size(); }
  /// The step undo() / redo() would take (null when there is none).
  Command* next_undo() const { return undo_.empty() ? nullptr : undo_.back().command.get(); }
  Command* next_redo() const { return redo_.empty() ? nullptr : redo_.back().command.get(); }
  /// Moves the top undo step to the redo stack (the caller reverts it) and back.
  void undone();
  void redone();

  /// Identifies the current state of the document: equal values mean equal documents.
  std::uint64_t position() const { return undo_.empty() ? 0 : undo_.back().serial; }
  /// Marks the current position as what is on disk; `never`: nothing on disk matches (a recovered
  /// autosave).
  void mark_saved() { saved_ = position(); }
  void mark_never_saved() { saved_ = kNever; }
  bool dirty() const { return saved_ != position(); }

 private:
  struct Step {
    std::unique_ptr<Command> command;
    std::uint64_t serial;
    bool open;  ///< a drag that may still merge
  };
  static constexpr std::uint64_t kNever = ~std::uint64_t{0};
  std::vector<Step> undo_, redo_;
  std::uint64_t next_serial_ = 1;
  std::uint64_t saved_ = 0;
};

}  // namespace handrig::editor
