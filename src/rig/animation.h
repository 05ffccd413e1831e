#pragma once
// The animation file (DESIGN.md §4): joint angles over time, one track per joint DOF.
//
//   {"format": "handrig-animation", "version": "1.0", "fps": 30, "rig": "hand.rig.json",
//    "tracks": {"index_pip.flex": [{"time": 0, "angle": 0, "interpolation": "smooth"},
//                                  {"time": 1.5, "angle": 90, "interpolation": "linear"}], ...}}
//
// Times in seconds, strictly increasing within a track; angles in degrees. A key's interpolation
// governs the span from it to the next key: `linear`, `smooth` (cubic ease in and out, zero slope
// at both keys) or `step` (the key's angle holds until the next key). Before the first key and
// after the last the end keys hold. `rig` (optional) is a path relative to the file's folder.
#include <optional>
#include <string>
#include <vector>

#include "rig/rig.h"

namespace handrig {

enum class Interpolation { Linear, Smooth, Step };

struct AnimationKey {
  double time = 0;   ///< seconds
  double angle = 0;  ///< degrees
  Interpolation interpolation = Interpolation::Linear;
  friend bool operator==(const AnimationKey&, const AnimationKey&) = default;
};

struct AnimationTrack {
  std::string joint;
  std::string dof;
  std::vector<AnimationKey> keys;  ///< at least one, times strictly increasing
  friend bool operator==(const AnimationTrack&, const AnimationTrack&) = default;
};

struct Animation {
  double fps = 30;  ///< > 0: the frame rate exports sample at
  std::vector<AnimationTrack> tracks;  ///< unique joint.dof, sorted by it (files round-trip)
  std::optional<std::string> rig;      ///< as written in the file
  friend bool operator==(const Animation&, const Animation&) = default;
};

/// Reads an animation file. With a skeleton, every track must name one of its joints and DOFs
/// (`walk.json: /tracks/index_pip.bend: joint index_pip has no DOF "bend"`). Throws InputError
/// naming the file and JSON pointer for every other fault too: syntax, header, types, a missing
/// field, fps <= 0, a track name not JOINT.DOF, an empty track, times not increasing, an unknown
/// interpolation.
Animation read_animation(const std::string& path, const Skeleton* skeleton = nullptr);
Animation parse_animation(const std::string& text, const std::string& name, const Skeleton* skeleton = nullptr);

/// The animation as file text (deterministic; parse_animation(animation_text(a)) == a).
std::string animation_text(const Animation& animation);
/// Atomic save keeping `PATH.bak`.
void save_animation(const std::string& path, const Animation& animation);

/// The time of the last key of any track (0 for no tracks), seconds.
double animation_duration(const Animation& animation);
/// One track's angle at time t, degrees.
double sample_track(const AnimationTrack& track, double t);
/// The pose at time t: every track's angle (DOFs without a track are left out).
PoseAngles sample_animation(const Animation& animation, double t);

}  // namespace handrig
