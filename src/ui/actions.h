#pragma once
// What the panels ask for: each panel reads the state and queues actions on the Workspace
// instead of changing it while ImGui draws; the window runs them after the frame's UI is built,
// where an exception becomes the error modal.
#include <functional>
#include <utility>
#include <vector>

namespace handrig::ui {

class Workspace;

using Action = std::function<void(Workspace&)>;

class Actions {
 public:
  void add(Action action) { actions_.push_back(std::move(action)); }
  bool empty() const { return actions_.empty(); }
  /// Runs the queued actions in order and clears the queue; the first that throws stops the rest
  /// (they are dropped) and the exception propagates.
  void run(Workspace& workspace) {
    std::vector<Action> queued;
    queued.swap(actions_);
    for (Action& action : queued) action(workspace);
  }

 private:
  std::vector<Action> actions_;
};

}  // namespace handrig::ui
