#include "editor/rig_export.h"

#include <cmath>
#include <filesystem>

#include "bake/bake_json.h"
#include "dffd/error.h"
#include "exchange/gltf_export.h"
#include "rig/posing.h"
#include "rig/rig_deformer.h"

namespace handrig {

SampledAnimation sample_animation_frames(const Animation& animation, const Skeleton& skeleton, const std::string& file) {
  SampledAnimation out;
  const double end = animation_duration(animation);
  const int frames = std::max(1, static_cast<int>(std::ceil(end * animation.fps - 1e-9)) + 1);
  for (int i = 0; i < frames; ++i) {
    const double t = std::min(i / animation.fps, end);
    out.times.push_back(t);
    out.poses.push_back(resolve_pose(skeleton, sample_animation(animation, t), file).angles);
  }
  return out;
}

RigExportResult export_rig_gltf(const Rig& rig, const Mesh& mesh, const std::string& out, const RigExportOptions& options) {
  if (options.influences != 4 && options.influences != 8) throw InputError("influences must be 4 or 8");
  std::vector<Animation> animations;
  for (const std::string& file : options.animation_files) animations.push_back(read_animation(file, &rig.skeleton));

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
  for (std::size_t a = 0; a < animations.size(); ++a) {
    const std::string& file = options.animation_files[a];
    const SampledAnimation frames = sample_animation_frames(animations[a], rig.skeleton, file);
    GltfAnimation g{std::filesystem::path(file).stem().string(), frames.times, frames.poses, {}};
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
