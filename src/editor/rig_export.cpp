#include "editor/rig_export.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bake/bake_json.h"
#include "dffd/error.h"
#include "exchange/gltf_export.h"
#include "rig/posing.h"
#include "rig/rig_deformer.h"

namespace handrig {

namespace {

bool steps_only(const AnimationTrack& track) {
  for (std::size_t k = 0; k + 1 < track.keys.size(); ++k)
    if (track.keys[k].interpolation != Interpolation::Step) return false;
  return true;
}

}  // namespace

SampledAnimation sample_animation_frames(const Animation& animation, const Skeleton& skeleton, const std::string& file) {
  SampledAnimation out;
  const double end = animation_duration(animation);
  const int frames = std::max(1, static_cast<int>(std::ceil(end * animation.fps - 1e-9)) + 1);
  std::vector<double> times, steps;
  for (int i = 0; i < frames; ++i) times.push_back(std::min(i / animation.fps, end));
  for (const AnimationTrack& track : animation.tracks)
    for (std::size_t k = 0; k < track.keys.size(); ++k) {
      times.push_back(track.keys[k].time);
      if (k > 0 && track.keys[k - 1].interpolation == Interpolation::Step && track.keys[k - 1].angle != track.keys[k].angle)
        steps.push_back(track.keys[k].time);
    }
  std::sort(times.begin(), times.end());
  const double tie = 1e-6 * std::max(1.0, end);  // times closer than this are one (floats in the file)
  times.erase(std::unique(times.begin(), times.end(), [&](double a, double b) { return b - a < tie; }), times.end());
  std::vector<double> before;
  for (const double t : steps) {
    const auto at = std::lower_bound(times.begin(), times.end(), t - tie);
    if (at == times.begin() || t - *(at - 1) < 4 * tie) continue;
    before.push_back(std::max(t - 1e-3, (*(at - 1) + t) / 2));
  }
  times.insert(times.end(), before.begin(), before.end());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(), [&](double a, double b) { return b - a < tie; }), times.end());
  out.times = times;
  for (const double t : times) out.poses.push_back(resolve_pose(skeleton, sample_animation(animation, t), file).angles);

  std::vector<int> animated(skeleton.size(), 0);  // 0: no track, 1: steps only, 2: otherwise
  for (const AnimationTrack& track : animation.tracks)
    if (const std::optional<int> j = skeleton.find(track.joint)) animated[*j] = std::max(animated[*j], steps_only(track) ? 1 : 2);
  out.step_weights = std::count(animated.begin(), animated.end(), 1) > 0 && std::count(animated.begin(), animated.end(), 2) == 0;
  for (const int a : animated) out.step_joints.push_back(a != 2);
  return out;
}

RigExportResult export_rig_gltf(const Rig& rig, const Mesh& mesh, const std::string& out, const RigExportOptions& options) {
  if (options.influences != 4 && options.influences != 8) throw InputError("influences must be 4 or 8");
  std::vector<std::pair<std::string, Animation>> animations;  // (file or name, animation)
  for (const std::string& file : options.animation_files) animations.push_back({file, read_animation(file, &rig.skeleton)});
  animations.insert(animations.end(), options.animations.begin(), options.animations.end());

  const auto progress = [&](double f, const std::string& what) {
    if (options.progress) options.progress(f, what);
  };
  progress(0, "freezing the rig");
  const RigDeformer deformer(rig, mesh.positions);
  BakeOptions bake;
  bake.influences = options.influences;
  bake.correctives = options.correctives;
  bake.progress = [&](double f, const std::string& what) { progress(0.05 + 0.9 * f, what); };
  RigExportResult result{bake_rig(deformer, mesh.positions, bake), 0};
  const BakedSkin& skin = result.bake.skin;

  GltfExport scene;
  scene.mesh = &mesh;
  scene.skeleton = &rig.skeleton;
  scene.scale = options.scale;
  scene.weights = {skin.weights.influences, skin.weights.joints, skin.weights.weights};
  const std::vector<std::string> names = corrective_names(skin, rig.skeleton);
  for (std::size_t t = 0; t < skin.correctives.size(); ++t)
    scene.targets.push_back({names[t], skin.correctives[t].vertices, skin.correctives[t].deltas});
  scene.node_extras_json = corrective_extras_json(skin, rig.skeleton);
  for (const auto& [file, animation] : animations) {
    const SampledAnimation frames = sample_animation_frames(animation, rig.skeleton, file);
    GltfAnimation g{std::filesystem::path(file).stem().string(), frames.times, frames.poses, {}};
    g.step = frames.step_joints;
    g.step.push_back(frames.step_weights);
    for (const JointAngles& pose : frames.poses) {
      std::vector<double> w;
      for (const Corrective& c : skin.correctives) w.push_back(corrective_weight(c, pose));
      g.morph_weights.push_back(w);
    }
    scene.animations.push_back(std::move(g));
  }
  result.animations = static_cast<int>(scene.animations.size());
  progress(0.97, "writing " + out);
  write_gltf(out, scene);
  progress(1, "exported");
  return result;
}

void export_posed_gltf(const Mesh& posed, const std::string& out, double scale) {
  GltfExport scene;
  scene.mesh = &posed;
  scene.scale = scale;
  write_gltf(out, scene);
}

}  // namespace handrig
