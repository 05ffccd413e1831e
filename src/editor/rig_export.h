#pragma once
// A rig out to an engine (issue 18), shared by `handrig export` and the editor's File > Export:
// bake the DFFD into LBS weights and pose correctives (bake/bake.h), sample the animation files,
// bake the correctives' weights into each animation, and write glTF 2.0 (exchange/gltf_export.h).
// Lengths in the rig's units (centimetres unless it says otherwise); `scale` converts them for
// the file (0.01: metres, glTF's unit).
#include <functional>
#include <string>
#include <vector>

#include "bake/bake.h"
#include "mesh/mesh.h"
#include "rig/animation.h"
#include "rig/rig.h"

namespace handrig {

struct RigExportOptions {
  int influences = 4;
  int correctives = 32;
  std::vector<std::string> animation_files;
  /// Animations already read (the editor's timeline), each with its glTF name, after the files'.
  std::vector<std::pair<std::string, Animation>> animations;
  double scale = 0.01;
  std::function<void(double, const std::string&)> progress;  ///< fraction done (0..1), stage
};

struct RigExportResult {
  BakeResult bake;
  int animations = 0;
};

/// Samples of `animation`: its frames at its fps from 0 to its duration (the last key's time, the
/// last frame on it), every key's time, and for each step key whose angle changes at the next key,
/// the instant just before that key (1 ms, or half the gap to the sample before) holding the
/// step's angle; each pose clamped to the joints' limits. A joint whose tracks are all steps is
/// constant between samples (a glTF STEP channel reproduces it exactly), and so are the morph
/// weights when every animated joint is. Throws InputError (naming `file`) for a track the
/// skeleton does not have.
struct SampledAnimation {
  std::vector<double> times;       ///< seconds, increasing
  std::vector<JointAngles> poses;  ///< one per time
  std::vector<bool> step_joints;   ///< per joint: constant between samples (no track, or steps only)
  bool step_weights = false;       ///< some joint is animated, every animated joint by steps only
};
SampledAnimation sample_animation_frames(const Animation& animation, const Skeleton& skeleton, const std::string& file);

/// Bakes and writes `out` (.glb or .gltf). Throws InputError for a bad animation file, options
/// out of range or a failed write.
RigExportResult export_rig_gltf(const Rig& rig, const Mesh& mesh, const std::string& out, const RigExportOptions& options);

/// One posed skin as a plain glTF mesh (no skeleton).
void export_posed_gltf(const Mesh& posed, const std::string& out, double scale);

}  // namespace handrig
