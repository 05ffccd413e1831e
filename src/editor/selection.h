#pragma once
// What the user has selected: control points (in the order they were picked: a wrinkle created
// from the selection takes its line in that order), one wrinkle, one joint. Each part is
// independent of the others.
#include <optional>
#include <string>
#include <vector>

namespace handrig::editor {

struct Selection {
  std::vector<int> points;             ///< control point ids, unique, in selection order
  std::optional<std::string> wrinkle;  ///< a wrinkle's name
  std::optional<std::string> joint;    ///< a joint's name
  friend bool operator==(const Selection&, const Selection&) = default;
};

}  // namespace handrig::editor
