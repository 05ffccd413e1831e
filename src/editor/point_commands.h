#pragma once
// Commands on control points: spawn from a pick, delete, move at rest, change kind or weight.
// Each is one undo step; an impossible edit throws InputError and changes nothing.
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "editor/command.h"
#include "editor/spawn_placement.h"

namespace handrig::editor {

/// Spawns a point of `kind` from `pick` (spawned_point(): standard and inflation points over the
/// triangle at `offset` mesh units, default from `defaults`; constraint points on its nearest
/// vertex, refused when a constraint point holds it). The point gets the next free id, joins the
/// influenced set of the selected wrinkle, or without one of the (first) wrinkle of the joint
/// whose segment holds the picked place, so posing moves it at once (the note names the wrinkle),
/// and is added to the selection.
std::unique_ptr<Command> spawn_point(PointKind kind, SkinPick pick, std::optional<double> offset = std::nullopt,
                                     SpawnOffsets defaults = {});

/// Deletes the points `ids`, taking them out of every wrinkle (a wrinkle whose inflation point
/// goes loses its curve too; a closed line left with fewer than 3 points opens). Refused for an
/// axis point of a wrinkle and when fewer than 4 points would remain.
std::unique_ptr<Command> delete_points(std::vector<int> ids);

/// Moves points at rest to the given positions (mesh units). A constraint point re-binds to the
/// free vertex nearest to where it is dropped and sits on it. Refused when a point would land on
/// another. Consecutive moves of one set of points in a drag merge into one step: give each the
/// targets relative to the drag's start.
std::unique_ptr<Command> move_points(std::vector<std::pair<int, glm::dvec3>> targets);

/// Changes the kind of the points `ids`. Becoming a constraint point binds to the free vertex
/// nearest to the point and moves it there; leaving constraint unbinds it where it is. Refused
/// for a wrinkle's inflation point turned into another kind.
std::unique_ptr<Command> set_point_kind(std::vector<int> ids, PointKind kind);

/// Sets the weight (> 0) of the points `ids`.
std::unique_ptr<Command> set_point_weight(std::vector<int> ids, double weight);

}  // namespace handrig::editor
