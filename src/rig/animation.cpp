#include "rig/animation.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "mesh/atomic_file.h"
#include "rig/json_reader.h"
#include "rig/json_writer.h"

namespace handrig {
namespace {

constexpr const char* kFormat = "handrig-animation";

const char* interpolation_name(Interpolation i) {
  switch (i) {
    case Interpolation::Linear: return "linear";
    case Interpolation::Smooth: return "smooth";
    case Interpolation::Step: return "step";
  }
  return "linear";
}

Interpolation read_interpolation(const JsonValue& value) {
  const std::string name = value.string();
  if (name == "linear") return Interpolation::Linear;
  if (name == "smooth") return Interpolation::Smooth;
  if (name == "step") return Interpolation::Step;
  value.fail("unknown interpolation \"" + name + "\" (expected linear, smooth or step)");
}

AnimationTrack read_track(const std::string& key, const JsonValue& value, const Skeleton* skeleton) {
  const std::size_t dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size())
    value.fail("a track is named JOINT.DOF, e.g. index_pip.flex");
  AnimationTrack track{key.substr(0, dot), key.substr(dot + 1), {}};
  if (skeleton) {
    const std::optional<int> j = skeleton->find(track.joint);
    if (!j) value.fail("the skeleton has no joint \"" + track.joint + "\"");
    if (!skeleton->find_dof(*j, track.dof)) value.fail("joint " + track.joint + " has no DOF \"" + track.dof + "\"");
  }
  const std::vector<JsonValue> keys = value.elements();
  if (keys.empty()) value.fail("a track needs at least one key");
  for (const JsonValue& k : keys) {
    k.expect_object();
    AnimationKey out{k.at("time").number(), k.at("angle").number(), Interpolation::Linear};
    if (const auto i = k.find("interpolation")) out.interpolation = read_interpolation(*i);
    if (!track.keys.empty() && out.time <= track.keys.back().time)
      k.at("time").fail("key times must increase (the previous key is at " + std::to_string(track.keys.back().time) + " s)");
    track.keys.push_back(out);
  }
  return track;
}

Animation animation_from_file(const JsonFile& file, const Skeleton* skeleton) {
  file.check_header(kFormat, 1);
  const JsonValue root = file.root();
  Animation out;
  const JsonValue fps = root.at("fps");
  out.fps = fps.number();
  if (!(out.fps > 0)) fps.fail("fps must be positive");
  if (const auto rig = root.find("rig")) out.rig = rig->string();
  const JsonValue tracks = root.at("tracks");
  tracks.expect_object();
  for (const auto& item : tracks.json().items())
    out.tracks.push_back(read_track(item.key(), tracks.at(item.key()), skeleton));
  std::sort(out.tracks.begin(), out.tracks.end(),
            [](const AnimationTrack& a, const AnimationTrack& b) { return a.joint + "." + a.dof < b.joint + "." + b.dof; });
  return out;
}

}  // namespace

Animation read_animation(const std::string& path, const Skeleton* skeleton) {
  return animation_from_file(JsonFile::read(path), skeleton);
}

Animation parse_animation(const std::string& text, const std::string& name, const Skeleton* skeleton) {
  return animation_from_file(JsonFile::parse(text, name), skeleton);
}

std::string animation_text(const Animation& animation) {
  nlohmann::ordered_json root{{"format", kFormat}, {"version", "1.0"}, {"fps", animation.fps}};
  if (animation.rig) root["rig"] = *animation.rig;
  nlohmann::ordered_json tracks = nlohmann::ordered_json::object();
  for (const AnimationTrack& t : animation.tracks) {
    nlohmann::ordered_json keys = nlohmann::ordered_json::array();
    for (const AnimationKey& k : t.keys)
      keys.push_back({{"time", k.time}, {"angle", k.angle}, {"interpolation", interpolation_name(k.interpolation)}});
    tracks[t.joint + "." + t.dof] = keys;
  }
  root["tracks"] = tracks;
  return json_text(root);
}

void save_animation(const std::string& path, const Animation& animation) {
  save_with_backup(path, animation_text(animation));
}

double animation_duration(const Animation& animation) {
  double end = 0;
  for (const AnimationTrack& t : animation.tracks) end = std::max(end, t.keys.back().time);
  return end;
}

double sample_track(const AnimationTrack& track, double t) {
  const std::vector<AnimationKey>& keys = track.keys;
  if (t <= keys.front().time) return keys.front().angle;
  if (t >= keys.back().time) return keys.back().angle;
  const auto next = std::upper_bound(keys.begin(), keys.end(), t, [](double x, const AnimationKey& k) { return x < k.time; });
  const AnimationKey& a = *(next - 1);
  const AnimationKey& b = *next;
  double s = (t - a.time) / (b.time - a.time);
  switch (a.interpolation) {
    case Interpolation::Step: return a.angle;
    case Interpolation::Smooth: s = s * s * (3 - 2 * s); break;
    case Interpolation::Linear: break;
  }
  return a.angle + (b.angle - a.angle) * s;
}

PoseAngles sample_animation(const Animation& animation, double t) {
  PoseAngles pose;
  for (const AnimationTrack& track : animation.tracks) pose[track.joint][track.dof] = sample_track(track, t);
  return pose;
}

}  // namespace handrig
