#pragma once
// Scenes built from primitives (no rig) for the render tests: a finger-like capsule bent at two
// knuckles, with control points, a wrinkle line, bones and a heat map.
#include "mesh/mesh.h"
#include "render/scene.h"
#include "view/camera.h"

namespace handrig::render::testing {

/// A capsule "finger" (radius 0.9 cm, 7 cm between the cap centres, along +y from the origin),
/// bent towards the palm (-z) by `bend_deg` at y = 2.5 and again at y = 5.
Mesh bent_finger(double bend_deg);

/// Where a point on the straight finger's axis at height y goes when the finger is bent.
glm::dvec3 bent_axis_point(double y, double bend_deg);

/// The finger as a Scene skin (versions 1).
Skin skin_of(const Mesh& mesh);

/// The finger with the rig-like overlay: control points of every kind on and around it (one
/// selected), a closed wrinkle line round the first knuckle with two axis points marked, and a
/// skeleton of four joints along the axis (the second selected).
Scene finger_scene(double bend_deg);

/// A heat value per vertex: 1 at the vertex nearest `peak`, falling smoothly to 0 at `radius` cm.
std::vector<float> heat_around(const Mesh& mesh, const glm::dvec3& peak, double radius);

}  // namespace handrig::render::testing
