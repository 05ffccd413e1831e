#pragma once
// The time the editor's autosave goes by, injectable so tests can advance it by hand.

namespace handrig::editor {

/// A monotonic clock in seconds (any origin).
class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_seconds() const = 0;
};

/// std::chrono::steady_clock.
class SteadyClock : public Clock {
 public:
  double now_seconds() const override;
};

}  // namespace handrig::editor
