#pragma once
// Rig scenes for the render tests: the one-finger test rig (tests/data/rigs/finger.rig.json) and
// the bundled hand (assets/hand.rig.json, when it exists), frozen, posed and turned into Scenes by
// ui::build_rig_scene, exactly as `handrig render` does; and the colour probes the rig checks use.
#include <optional>
#include <string>

#include "render/palette.h"
#include "render/scene.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "ui/posed_rig.h"
#include "view/camera.h"

namespace handrig::render::testing {

/// A rig file and its mesh, frozen once.
struct TestRig {
  LoadedRig loaded;
  std::optional<RigDeformer> deformer;
};

/// Loads and freezes the rig at `path` (absolute).
TestRig load_test_rig(const std::string& path);
/// tests/data/rigs/finger.rig.json in the source tree.
std::string finger_rig_path();
/// assets/hand.rig.json in the source tree (it may not exist yet).
std::string hand_rig_path();

/// The finger bent at both joints: mcp.flex 45, pip.flex 90.
PoseAngles finger_bent_pose();
/// A fist: every finger mcp 80, pip 95, dip 60; thumb_cmc flex 30 abduct 20, thumb_mcp 45, thumb_ip 50.
PoseAngles hand_fist_pose();

/// One posed rig and its picture.
struct RigShot {
  ui::PosedRig posed;
  Scene scene;
};

/// Poses `rig` (angles clamped to the joints' limits) and builds its scene with `layers` and
/// `selection`, the heat of `layers.heat_point` included.
RigShot shoot(const TestRig& rig, const PoseAngles& pose, const ui::RigLayers& layers,
              const ui::RigSelection& selection = {});

/// A camera framing the posed skin from `v` (as `handrig render` frames it).
view::Camera framing(const RigShot& shot, view::NamedView v, double aspect);

/// True when `kind`'s palette colour is nearer in chromaticity to `c` than any other kind's.
bool reads_as(const Rgb& c, SphereKind kind);

}  // namespace handrig::render::testing
