#pragma once
// Long work off the window's thread: auto-rig, morphology, opening a rig or importing a mesh, each
// ending in a full freeze that takes seconds on a large mesh. One job at a time runs on a worker
// thread and computes into its own objects only (never the editor); what it returns is an Action
// the window runs on its own thread when the job is done, so every edit still happens there.
#include <chrono>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "ui/actions.h"

namespace handrig::ui {

/// What a running job reports: the stage it is in and how far along it is, in [0, 1]. Safe to
/// set from the worker while the window reads it.
class WorkProgress {
 public:
  void set(std::string stage, double fraction);
  struct Snapshot {
    std::string stage;
    double fraction = 0;
  };
  Snapshot get() const;

 private:
  mutable std::mutex mutex_;
  Snapshot now_;
};

class BackgroundWork {
 public:
  /// Computes on the worker thread; returns what the window then does with the result. An
  /// exception it throws reaches the window instead, when the finished job is taken.
  using Job = std::function<Action(WorkProgress&)>;

  BackgroundWork() = default;
  ~BackgroundWork();  ///< waits for a running job (its result is dropped)
  BackgroundWork(const BackgroundWork&) = delete;
  BackgroundWork& operator=(const BackgroundWork&) = delete;

  /// Starts `job`, titled `title` ("auto-rig") for the progress dialog. Throws InputError when a
  /// job is already running.
  void start(std::string title, Job job);
  /// A job was started and its result not yet taken.
  bool busy() const { return worker_.joinable(); }
  const std::string& title() const { return title_; }
  WorkProgress::Snapshot progress() const { return progress_.get(); }
  double seconds() const;
  /// Called on the worker thread when a job has finished (the window posts an empty event so
  /// that it wakes from waiting and applies the result at once). Must be thread-safe.
  void set_wake(std::function<void()> wake);

  /// When the job has finished: its Action (which rethrows the job's exception when run), and the
  /// work is no longer busy. nullopt while it runs or when there is none.
  std::optional<Action> take_finished();

 private:
  std::thread worker_;
  std::string title_;
  WorkProgress progress_;
  std::chrono::steady_clock::time_point started_;
  std::mutex mutex_;  // guards done_, result_, error_
  bool done_ = false;
  Action result_;
  std::exception_ptr error_;
  std::function<void()> wake_;  // guarded by mutex_ too
};

}  // namespace handrig::ui
