#include "editor/animation_edit.h"

#include <algorithm>
#include <cmath>

#include "dffd/error.h"
#include "editor/rig_lookup.h"

namespace handrig::editor {
namespace {

bool same_time(double a, double b) { return std::abs(a - b) < kKeyTimeTolerance; }

std::string track_name(const AnimationTrack& t) { return t.joint + "." + t.dof; }

void check_time(double time) {
  if (!(std::isfinite(time) && time >= 0)) throw InputError("a key's time must be a number of seconds >= 0, got " + format_value(time));
}

}  // namespace

void set_key(Animation& animation, const std::string& joint, const std::string& dof, double time, double angle,
             Interpolation interpolation) {
  check_time(time);
  if (!std::isfinite(angle)) throw InputError(joint + "." + dof + ": a key's angle must be a finite number");
  const std::string name = joint + "." + dof;
  auto track = std::find_if(animation.tracks.begin(), animation.tracks.end(), [&](const AnimationTrack& t) { return track_name(t) == name; });
  if (track == animation.tracks.end()) {
    track = animation.tracks.insert(
        std::upper_bound(animation.tracks.begin(), animation.tracks.end(), name,
                         [](const std::string& n, const AnimationTrack& t) { return n < track_name(t); }),
        AnimationTrack{joint, dof, {}});
  }
  std::vector<AnimationKey>& keys = track->keys;
  const AnimationKey key{time, angle, interpolation};
  for (AnimationKey& k : keys)
    if (same_time(k.time, time)) {
      k = key;
      return;
    }
  keys.insert(std::upper_bound(keys.begin(), keys.end(), time, [](double t, const AnimationKey& k) { return t < k.time; }), key);
}

int key_pose(Animation& animation, const Skeleton& skeleton, const JointAngles& angles, const std::vector<int>& joints, double time,
             Interpolation interpolation) {
  check_time(time);
  int keyed = 0;
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    if (!joints.empty() && std::find(joints.begin(), joints.end(), static_cast<int>(j)) == joints.end()) continue;
    const Joint& joint = skeleton.joint(static_cast<int>(j));
    for (std::size_t d = 0; d < joint.dofs.size(); ++d, ++keyed)
      set_key(animation, joint.name, joint.dofs[d].name, time, angles[j][d], interpolation);
  }
  return keyed;
}

int delete_keys_at(Animation& animation, double time) {
  int deleted = 0;
  for (AnimationTrack& t : animation.tracks) {
    const auto before = t.keys.size();
    std::erase_if(t.keys, [&](const AnimationKey& k) { return same_time(k.time, time); });
    deleted += static_cast<int>(before - t.keys.size());
  }
  std::erase_if(animation.tracks, [](const AnimationTrack& t) { return t.keys.empty(); });
  return deleted;
}

int move_keys_at(Animation& animation, double from, double to) {
  check_time(to);
  Animation moved = animation;
  int count = 0;
  for (AnimationTrack& t : moved.tracks) {
    for (std::size_t k = 0; k < t.keys.size(); ++k) {
      if (!same_time(t.keys[k].time, from)) continue;
      const bool past_previous = k > 0 && t.keys[k - 1].time >= to - kKeyTimeTolerance;
      const bool past_next = k + 1 < t.keys.size() && t.keys[k + 1].time <= to + kKeyTimeTolerance;
      if (past_previous || past_next)
        throw InputError("track " + track_name(t) + " has a key at or beyond " + format_value(to) + " s: move keys between their neighbours");
      t.keys[k].time = to;
      ++count;
    }
  }
  animation = std::move(moved);
  return count;
}

std::vector<double> key_times(const Animation& animation) {
  std::vector<double> times;
  for (const AnimationTrack& t : animation.tracks)
    for (const AnimationKey& k : t.keys) times.push_back(k.time);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(), same_time), times.end());
  return times;
}

std::string animation_path_for(const std::string& rig_path) {
  if (rig_path.empty()) return {};
  std::string base = rig_path;
  for (const std::string tail : {".rig.json", ".json"})
    if (base.size() > tail.size() && base.compare(base.size() - tail.size(), tail.size(), tail) == 0) {
      base.resize(base.size() - tail.size());
      break;
    }
  return base + ".anim.json";
}

}  // namespace handrig::editor
