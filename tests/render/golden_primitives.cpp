// Golden scenes from primitives: the bent capsule finger with the full overlay, its heat map,
// x-ray with wireframe, the skin alone from the side, and a coarse torus and ball in wireframe.
#include "golden_cases.h"
#include "mesh/primitives.h"
#include "test_scenes.h"

namespace handrig::render::testing {
namespace {

view::Camera framed(const Scene& scene, view::NamedView v, double aspect) {
  return view::frame_box(view::bounds_of(scene.skin.positions), v, aspect);
}

}  // namespace
}  // namespace handrig::render::testing

using namespace handrig;
using namespace handrig::render::testing;

HANDRIG_GOLDEN(finger_overlay) {
  GoldenShot shot{finger_scene(35)};
  shot.camera = framed(shot.scene, view::NamedView::three_quarter, 4.0 / 3);
  return shot;
}

HANDRIG_GOLDEN(finger_skin_side) {
  GoldenShot shot{finger_scene(50)};
  shot.scene.display.overlays = false;
  shot.camera = framed(shot.scene, view::NamedView::side, 4.0 / 3);
  return shot;
}

HANDRIG_GOLDEN(finger_heat_back) {
  GoldenShot shot{finger_scene(20)};
  const Mesh finger = bent_finger(20);
  shot.scene.skin.heat = heat_around(finger, bent_axis_point(4.0, 20) + glm::dvec3{0, 0, 0.9}, 2.5);
  shot.scene.display.heat = true;
  shot.scene.display.overlays = false;
  shot.camera = framed(shot.scene, view::NamedView::back, 4.0 / 3);
  return shot;
}

HANDRIG_GOLDEN(finger_xray_wireframe) {
  GoldenShot shot{finger_scene(35)};
  shot.scene.display.xray = true;
  shot.scene.display.wireframe = true;
  shot.camera = framed(shot.scene, view::NamedView::three_quarter, 4.0 / 3);
  return shot;
}

HANDRIG_GOLDEN(coarse_wireframe_palm) {
  GoldenShot shot;
  Mesh torus = make_torus(3, 1.1, 24, 12), ball = make_uv_sphere(1.6, 8, 16);
  auto& skin = shot.scene.skin;
  skin = skin_of(torus);
  for (auto& p : skin.positions) p = glm::dvec3{p.x, p.z + 4, p.y};  // stand the ring up, facing the palm view
  const int offset = static_cast<int>(skin.positions.size());
  for (const auto& p : ball.positions) skin.positions.push_back(p + glm::dvec3{0, 4, -2.5});
  for (auto t : ball.triangles) skin.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  shot.scene.display.wireframe = true;
  shot.camera = view::frame_box(view::bounds_of(skin.positions), view::NamedView::palm, 4.0 / 3);
  return shot;
}
