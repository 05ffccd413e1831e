#include "editor/clock.h"

#include <chrono>

namespace handrig::editor {

double SteadyClock::now_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace handrig::editor
