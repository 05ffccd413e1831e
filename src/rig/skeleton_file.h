#pragma once
// The skeleton file (DESIGN.md §4): `{"format": "handrig-skeleton", "version": "1.0",
// "joints": [{"name": "wrist", "parent": null, "center": [x, y, z],
//             "dofs": [{"name": "flex", "axis": [x, y, z], "min": -70, "max": 80}, ...]}, ...]}`.
#include <string>

#include "rig/skeleton.h"

namespace handrig {

/// Reads and checks a skeleton file: unique names, parents that exist, no cycles, one or two DOFs
/// with unique names, non-zero axes (normalised), min <= max.
Skeleton read_skeleton(const std::string& path);
Skeleton parse_skeleton(const std::string& text, const std::string& name);

/// The skeleton as file text (deterministic).
std::string skeleton_text(const Skeleton& skeleton);
/// Atomic save keeping `PATH.bak`.
void save_skeleton(const std::string& path, const Skeleton& skeleton);

}  // namespace handrig
