#pragma once
// The one exception type for bad input anywhere in handrig: its message is what the user reads.
#include <stdexcept>
#include <string>

namespace handrig {

/// Bad input (a file, a control set, a mesh) that the user can fix. Caught at the edge (command
/// line, window) and shown as it is; the command line exits with status 1.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace handrig
