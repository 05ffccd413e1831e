#pragma once
// The active tool: what a click or a drag in the viewport does. The window maps input to editor
// commands through it; the editor itself only keeps it.
#include <optional>
#include <string>
#include <string_view>

namespace handrig::editor {

enum class Tool {
  select,            ///< click: select a control point; drag: box selection
  spawn_standard,    ///< click on the skin: a standard point over the picked triangle
  spawn_constraint,  ///< click on the skin: a constraint point on the picked triangle's nearest vertex
  spawn_inflation,   ///< click on the skin: an inflation point over the picked triangle
  move_points,       ///< drag: move the selected points at rest, in the view plane
  pose_joint,        ///< drag: turn the selected joint
  move_joint,        ///< drag: move the selected joint's rest centre in the view plane
  wrinkle,           ///< click: edit the selected wrinkle's line, influenced set, axis or inflation point
};

/// What a click does with the Wrinkle tool, on the selected wrinkle.
enum class WrinkleStep {
  line,        ///< a point joins its line (at the end) or leaves it
  influenced,  ///< a point joins its influenced set or leaves it
  axis,        ///< two clicks: its axis points
  inflation,   ///< its inflation point
};
/// "line", "influenced", "axis", "inflation".
std::string to_string(WrinkleStep step);

/// "select", "spawn-standard", "spawn-constraint", "spawn-inflation", "move-points", "pose-joint",
/// "move-joint", "wrinkle".
std::string to_string(Tool tool);
std::optional<Tool> parse_tool(std::string_view name);

}  // namespace handrig::editor
