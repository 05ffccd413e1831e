#pragma once
// The golden images: each case makes a scene, a camera and a size; test_golden.cpp renders every
// registered case and compares it with tests/render/golden/NAME.png. Adding one is one definition
// in any .cpp of this folder (then render it, look at it, and bless it with HANDRIG_BLESS=1):
//
//   HANDRIG_GOLDEN(hand_fist) { return {scene, view::frame_box(box, view::NamedView::back, 4.0 / 3), 480, 360}; }
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "render/scene.h"
#include "view/camera.h"

namespace handrig::render::testing {

struct GoldenShot {
  Scene scene;
  view::Camera camera;
  int width = 480;
  int height = 360;
};

struct GoldenCase {
  std::string name;  ///< the golden file's name, [a-z0-9_]
  std::function<GoldenShot()> make;
};

/// GoogleTest prints a case by its name.
inline void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

/// Every registered case, in registration order within a file.
std::vector<GoldenCase>& golden_cases();
/// Adds a case; returns true (for static registration).
bool register_golden(std::string name, std::function<GoldenShot()> make);

}  // namespace handrig::render::testing

#define HANDRIG_GOLDEN(name)                                                                                      \
  static ::handrig::render::testing::GoldenShot handrig_golden_##name();                                         \
  [[maybe_unused]] static const bool handrig_golden_##name##_registered =                                        \
      ::handrig::render::testing::register_golden(#name, handrig_golden_##name);                                 \
  static ::handrig::render::testing::GoldenShot handrig_golden_##name()
