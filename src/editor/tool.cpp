#include "editor/tool.h"

#include <array>
#include <utility>

namespace handrig::editor {
namespace {

constexpr std::array<std::pair<Tool, const char*>, 8> kNames{{{Tool::select, "select"},
                                                              {Tool::spawn_standard, "spawn-standard"},
                                                              {Tool::spawn_constraint, "spawn-constraint"},
                                                              {Tool::spawn_inflation, "spawn-inflation"},
                                                              {Tool::move_points, "move-points"},
                                                              {Tool::pose_joint, "pose-joint"},
                                                              {Tool::move_joint, "move-joint"},
                                                              {Tool::wrinkle, "wrinkle"}}};

}  // namespace

std::string to_string(Tool tool) {
  for (const auto& [t, name] : kNames)
    if (t == tool) return name;
  return "select";
}

std::string to_string(WrinkleStep step) {
  switch (step) {
    case WrinkleStep::line: return "line";
    case WrinkleStep::influenced: return "influenced";
    case WrinkleStep::axis: return "axis";
    case WrinkleStep::inflation: return "inflation";
  }
  return "line";
}

std::optional<Tool> parse_tool(std::string_view name) {
  for (const auto& [t, n] : kNames)
    if (name == n) return t;
  return std::nullopt;
}

}  // namespace handrig::editor
