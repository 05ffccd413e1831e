#pragma once
// A file's joint names mapped onto the default hand's (DESIGN.md §3), for the naming schemes users
// have: OpenXR / WebXR (`index-finger-phalanx-proximal`, `XR_HAND_JOINT_THUMB_METACARPAL_EXT`),
// Mixamo (`mixamorig:RightHandIndex1`), Unreal (`index_01_r`, `index_metacarpal_r`), Blender Rigify
// (`f_index.01.R`, `DEF-thumb.02.L`, `palm.01.R`). Tips map to `{digit}_tip` (not a joint of the
// rig: they shape the last segment).
#include <map>
#include <optional>
#include <string>

namespace handrig::exchange {

enum class Side { Unknown, Right, Left };

struct MappedName {
  std::string joint;  ///< `wrist`, `index_mcp`, ..., `thumb_ip`, or `{digit}_tip`
  Side side = Side::Unknown;
};

/// The default hand's name of the joint a file calls `name`, if the name says: words are split at
/// non-letters and lower-to-upper case changes, a namespace (`mixamorig:`) and Rigify's `DEF`,
/// `ORG`, `MCH` are dropped; the digit (`thumb`, `index`, `middle`, `ring`, `pinky`/`little`),
/// the segment by word (`metacarpal`, `proximal`, `intermediate`, `distal`, `tip`/`end`) or by
/// number (fingers 1-4: mcp, pip, dip, tip; thumb 1-4: cmc, mcp, ip, tip; Rigify's `palm.0N`: the
/// Nth finger's cmc), the side (`r`/`right`, `l`/`left`); `wrist` or `hand` alone is the wrist.
std::optional<MappedName> map_joint_name(const std::string& name);

/// A user's map from the file's joint names to the default hand's (`--joint-map FILE`, JSON
/// `{"format": "handrig-joint-map", "version": "1.0", "joints": {"FileName": "index_mcp", ...}}`).
/// Throws InputError naming the file and the JSON pointer on bad input, including a target that
/// is not a default hand joint or tip.
std::map<std::string, std::string> read_joint_map(const std::string& path);

/// True for the default hand's joint names and the tips `{digit}_tip`.
bool is_hand_joint_name(const std::string& name);

}  // namespace handrig::exchange
