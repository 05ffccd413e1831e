#pragma once
// The scene's overlays (spheres, polylines, skeleton) flattened into the per-instance records the
// instanced sphere and tube shaders read. No GL: what gets drawn, and in which colour, is testable.
#include <array>
#include <vector>

#include "render/palette.h"
#include "render/scene.h"

namespace handrig::render {

/// One sphere: centre (cm), radius (cm), colour (linear RGB), marks: highlight (1) + flag (2). 32 bytes.
struct SphereInstance {
  std::array<float, 4> center_radius;
  std::array<float, 4> color_marks;
  friend bool operator==(const SphereInstance&, const SphereInstance&) = default;
};

/// One tapered tube from `from` (radius r0) to `to` (radius r1), cm; colour, highlight. 48 bytes.
struct TubeInstance {
  std::array<float, 4> from_radius;
  std::array<float, 4> to_radius;
  std::array<float, 4> color_highlight;
  friend bool operator==(const TubeInstance&, const TubeInstance&) = default;
};

struct OverlayInstances {
  std::vector<SphereInstance> spheres;  ///< scene spheres, polyline joints and markers, joints, cage corners
  std::vector<TubeInstance> tubes;      ///< polyline segments, bones, cage edges
  friend bool operator==(const OverlayInstances&, const OverlayInstances&) = default;
};

/// sRGB palette colour -> linear, as the shaders light in linear RGB.
std::array<float, 3> to_linear(const Rgb& c);

/// Flattens the overlays into `out` (its vectors refilled, their storage kept): every Sphere in its
/// kind's colour (selected ones highlighted); each polyline as tubes between
/// consecutive points (and last to first when closed), a sphere of the tube's radius at each point
/// to round the corners, and a marker sphere at each marked point; each joint a sphere and each
/// joint with a parent a bone tapering from 0.55 x joint_radius at the parent to 0.25 x at the
/// child; the cage's corners as spheres of 2.5x its radius and its edges as tubes, in the cage
/// colour. Flagged spheres carry the flag mark. Indices and parents out of range are skipped.
void overlay_instances(const Scene& scene, OverlayInstances& out);
/// The same into a new value.
OverlayInstances overlay_instances(const Scene& scene);

}  // namespace handrig::render
