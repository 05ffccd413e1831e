#include "ui/background_work.h"

#include <utility>

#include "dffd/error.h"

namespace handrig::ui {

void WorkProgress::set(std::string stage, double fraction) {
  const std::lock_guard lock(mutex_);
  now_ = {std::move(stage), fraction};
}

WorkProgress::Snapshot WorkProgress::get() const {
  const std::lock_guard lock(mutex_);
  return now_;
}

BackgroundWork::~BackgroundWork() {
  if (worker_.joinable()) worker_.join();
}

void BackgroundWork::start(std::string title, Job job) {
  if (busy()) throw InputError("wait for " + title_ + " to finish first");
  title_ = std::move(title);
  progress_.set("starting", 0);
  started_ = std::chrono::steady_clock::now();
  done_ = false;
  result_ = nullptr;
  error_ = nullptr;
  worker_ = std::thread([this, job = std::move(job)] {
    Action result;
    std::exception_ptr error;
    try {
      result = job(progress_);
    } catch (...) {
      error = std::current_exception();
    }
    std::function<void()> wake;
    {
      const std::lock_guard lock(mutex_);
      result_ = std::move(result);
      error_ = error;
      done_ = true;
      wake = wake_;
    }
    if (wake) wake();
  });
}

void BackgroundWork::set_wake(std::function<void()> wake) {
  const std::lock_guard lock(mutex_);
  wake_ = std::move(wake);
}

double BackgroundWork::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::optional<Action> BackgroundWork::take_finished() {
  {
    const std::lock_guard lock(mutex_);
    if (!worker_.joinable() || !done_) return std::nullopt;
  }
  worker_.join();
  if (error_) return [error = error_](Workspace&) { std::rethrow_exception(error); };
  return std::move(result_);
}

}  // namespace handrig::ui
