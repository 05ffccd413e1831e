#include "app/render_frames.h"

#include <cmath>
#include <iostream>
#include <set>

#include "app/frame_sink.h"
#include "app/progress_bar.h"
#include "ui/posed_rig.h"

namespace handrig::app {

double frame_rate(const FramesRequest& request) {
  if (request.fps) return *request.fps;
  return request.animation ? request.animation->fps : 30;
}

int frame_count(const FramesRequest& request) {
  if (!request.animation) return request.turntable_frames;
  return static_cast<int>(std::floor(animation_duration(*request.animation) * frame_rate(request) + 1e-9)) + 1;
}

int render_frames(const LoadedRig& loaded, const RigDeformer& rig, const FramesRequest& request, render::OffscreenRenderer& renderer) {
  const int frames = frame_count(request);
  const double fps = frame_rate(request);
  FrameSink sink(request.out, request.width, request.height, fps);
  const double aspect = static_cast<double>(request.width) / request.height;
  const view::Camera rest_camera = view::frame_box(view::bounds_of(loaded.mesh.positions), request.view, aspect);
  std::set<std::string> clamped;
  ProgressBar bar("frames", true);
  for (int k = 0; k < frames; ++k) {
    PoseAngles pose = request.base_pose;
    if (request.animation)
      for (const auto& [joint, dofs] : sample_animation(*request.animation, k / fps))
        for (const auto& [dof, angle] : dofs) pose[joint][dof] = angle;
    const ResolvedPose resolved = resolve_pose(loaded.rig.skeleton, pose, loaded.path);
    clamped.insert(resolved.clamped.begin(), resolved.clamped.end());
    const ui::PosedRig posed = ui::pose_rig(rig, resolved.angles, request.layers.heat_point);
    render::Scene scene = ui::rig_scene(rig, loaded.mesh, posed, request.layers);
    scene.skin.texture = request.texture;
    view::Camera camera = request.frame_rest ? rest_camera : view::frame_box(view::bounds_of(posed.skin), request.view, aspect);
    if (request.turntable) camera.yaw_deg += 360.0 * k / frames;
    sink.write(renderer.render(scene, camera, request.width, request.height), k);
    bar.update(k + 1, frames);
  }
  sink.finish();
  for (const std::string& line : clamped) std::cerr << "handrig: warning: " << line << " (its limit)\n";
  return frames;
}

}  // namespace handrig::app
