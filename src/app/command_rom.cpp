// `handrig rom RIG.json [--steps N] [--worst K] [--pictures DIR] [--size WxH]`: the range-of-motion
// check (range_of_motion.h): a line per DOF with its worst step, then the K worst steps overall,
// each pictured from the side with the skin's wireframe when --pictures is given.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "app/frozen_rig.h"
#include "editor/range_of_motion.h"
#include "rig/rig_file.h"
#include "dffd/error.h"
#include "render/offscreen.h"
#include "ui/posed_rig.h"
#include "ui/rig_scene.h"
#include "view/camera.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage = "usage: handrig rom RIG.json [--steps N] [--worst K] [--pictures DIR] [--size WxH]\n";

constexpr const char* kHelp =
    "Range-of-motion check: turns each DOF of each joint alone from its lower to its upper limit\n"
    "in N steps (default 8) and counts the skin's faces turned over (posed normal against the rest\n"
    "normal turned by its joint). Prints each DOF's worst step and the K (default 5) worst steps;\n"
    "--pictures DIR writes a PNG of each of those (side and three-quarter views, wireframe).\n";

const CommandSyntax kSyntax{"rom", kUsage, kHelp, {{"steps", true}, {"worst", true}, {"pictures", true}, {"size", true}}, {"RIG.json"}};

int whole(const ParsedArgs& parsed, const char* name, int fallback, int max) {
  const auto text = parsed.value(name);
  if (!text) return fallback;
  const std::optional<int> n = parse_int(*text);
  if (!n || *n < 1 || *n > max)
    throw UsageError(std::string("--") + name + " " + *text + ": expected a whole number from 1 to " + std::to_string(max), kUsage);
  return *n;
}

int run_rom(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  const int steps = whole(parsed, "steps", 8, 1000), worst = whole(parsed, "worst", 5, 1000);
  int width = 480, height = 360;
  if (const auto s = parsed.value("size")) {
    const auto size = parse_size(*s, 1, 8192);
    if (!size) throw UsageError("--size " + *s + ": expected WIDTHxHEIGHT, e.g. 480x360", kUsage);
    width = size->first, height = size->second;
  }
  const LoadedRig loaded = load_rig(parsed.positionals[0]);
  const RigDeformer rig = frozen_rig(loaded);
  const std::vector<editor::MotionStep> all = editor::range_of_motion(loaded.mesh, rig, steps);
  const std::size_t faces = loaded.mesh.triangles.size();
  const auto line = [&](const editor::MotionStep& s) {
    char text[160];
    std::snprintf(text, sizeof text, "%s.%s at %.1f deg: %d of %zu faces turned over (%.2f%%)", s.joint.c_str(), s.dof.c_str(), s.angle,
                  s.turned_over, faces, 100.0 * s.turned_over / faces);
    return std::string(text);
  };
  std::cout << "range of motion of " << loaded.path << ": " << steps + 1 << " steps per DOF\n";
  for (std::size_t k = 0; k < all.size(); k += steps + 1) {
    const auto begin = all.begin() + static_cast<long>(k), end = begin + steps + 1;
    std::cout << "  worst of " << begin->joint << "." << begin->dof << ": "
              << line(*std::max_element(begin, end, [](const editor::MotionStep& a, const editor::MotionStep& b) { return a.turned_over < b.turned_over; }))
              << "\n";
  }
  std::vector<editor::MotionStep> sorted = all;
  std::stable_sort(sorted.begin(), sorted.end(), [](const editor::MotionStep& a, const editor::MotionStep& b) { return a.turned_over > b.turned_over; });
  sorted.resize(std::min<std::size_t>(sorted.size(), worst));
  std::cout << "worst steps:\n";
  const auto pictures = parsed.value("pictures");
  std::optional<render::OffscreenRenderer> renderer;
  if (pictures) {
    std::filesystem::create_directories(*pictures);
    try {
      renderer.emplace();
    } catch (const render::GlError& e) {
      throw InputError("rom: " + std::string(e.what()));
    }
  }
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const editor::MotionStep& s = sorted[k];
    std::cout << "  " << k + 1 << ". " << line(s);
    if (renderer) {
      ui::RigLayers layers;
      layers.wireframe = true;
      const ui::PosedRig posed = ui::pose_rig(rig, s.angles);
      const render::Scene scene = ui::rig_scene(rig, loaded.mesh, posed, layers);
      char name[128];
      std::snprintf(name, sizeof name, "%02zu-%s.%s-%.0f.png", k + 1, s.joint.c_str(), s.dof.c_str(), s.angle);
      const std::string path = (std::filesystem::path(*pictures) / name).string();
      const double aspect = static_cast<double>(width) / height;
      render::Image image(2 * width, height);
      for (int v = 0; v < 2; ++v) {
        const view::Camera camera = view::frame_box(view::bounds_of(posed.skin), v ? view::NamedView::three_quarter : view::NamedView::side, aspect);
        const render::Image half = renderer->render(scene, camera, width, height);
        for (int y = 0; y < height; ++y)
          std::copy_n(half.rgba.begin() + static_cast<long>(y) * width * 4, width * 4,
                      image.rgba.begin() + (static_cast<long>(y) * 2 * width + v * width) * 4);
      }
      render::write_png(image, path);
      std::cout << ": " << path;
    }
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

const Command kRomCommand{"rom", "handrig rom RIG.json [--steps N] [--worst K] [--pictures DIR] [--size WxH]",
                          "range-of-motion check: the poses where the skin turns over", run_rom};

}  // namespace handrig::app
