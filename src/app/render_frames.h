#pragma once
// The frames of `handrig render --animation A.json` and `--turntable`: the animation sampled at
// each frame time k / fps (k = 0 .. floor(duration * fps)) over the requested pose (stored pose,
// --pose, --set; the tracks replace the DOFs they name), or one pose seen from a camera turning
// once about the vertical through `frames` frames; both together turn while the hand moves. The
// camera frames the rest skin by default (it holds still), or each frame's posed skin.
#include <memory>
#include <optional>
#include <string>

#include "render/offscreen.h"
#include "rig/animation.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "ui/rig_scene.h"
#include "view/camera.h"

namespace handrig::app {

struct FramesRequest {
  std::optional<Animation> animation;
  PoseAngles base_pose;          ///< what the tracks are laid over
  bool turntable = false;
  int turntable_frames = 72;     ///< without an animation: the frames of one turn
  std::optional<double> fps;     ///< default: the animation's, else 30
  bool frame_rest = true;        ///< the camera frames the rest skin (else each frame's posed skin)
  int width = 800, height = 600;
  view::NamedView view = view::NamedView::three_quarter;
  ui::RigLayers layers;
  std::shared_ptr<const render::Image> texture;  ///< the skin's base-colour texture (with layers.texture), or null
  std::string out;               ///< frames/%04d.png or clip.mp4
};

/// Renders and writes every frame, a progress bar on stderr; returns the number of frames.
/// InputError for a pose the skeleton does not fit, a bad --out, ffmpeg failing.
int render_frames(const LoadedRig& loaded, const RigDeformer& rig, const FramesRequest& request, render::OffscreenRenderer& renderer);

/// The frame count and rate `request` asks for.
int frame_count(const FramesRequest& request);
double frame_rate(const FramesRequest& request);

}  // namespace handrig::app
