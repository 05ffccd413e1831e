// `handrig render RIG.json [--pose P.json] [--set JOINT.DOF=DEG ...] [--size WxH] [--view NAME]
// [--show ITEMS] --out SHOT.png`: a picture of the posed rig, without a display.
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "app/pose_args.h"
#include "dffd/error.h"
#include "render/offscreen.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "ui/posed_rig.h"
#include "view/camera.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage =
    "usage: handrig render RIG.json [--pose POSE.json] [--set JOINT.DOF=DEG ...] [--size WxH] [--view NAME]\n"
    "                      [--show skin,wireframe,controls,wrinkles,skeleton,cage,unassigned,xray,heat:ID]\n"
    "                      --out SHOT.png\n";

constexpr const char* kHelp =
    "usage: handrig render RIG.json [--pose POSE.json] [--set JOINT.DOF=DEG ...] [--size WxH] [--view NAME]\n"
    "                      [--show skin,wireframe,controls,wrinkles,skeleton,cage,unassigned,xray,heat:ID]\n"
    "                      --out SHOT.png\n"
    "\n"
    "Poses the rig (as `handrig pose` does) and renders it to a PNG without a display: EGL\n"
    "surfaceless, or OSMesa when EGL is unavailable (HANDRIG_GL_BACKEND=egl|osmesa chooses).\n"
    "The camera frames the posed skin from the named view.\n"
    "\n"
    "options:\n"
    "  --pose POSE.json        the pose to start from (default: the rig's stored pose)\n"
    "  --set JOINT.DOF=DEG     one angle, e.g. --set index_pip.flex=90 (repeatable)\n"
    "  --size WxH              image size in pixels (default 800x600)\n"
    "  --view NAME             front, back, palm, side or three-quarter (default three-quarter)\n"
    "  --show ITEMS            comma-separated layers (default skin; repeatable):\n"
    "                            skin       the skin\n"
    "                            wireframe  the skin's edges\n"
    "                            controls   control points, coloured by kind\n"
    "                            wrinkles   wrinkle lines, axis points marked\n"
    "                            skeleton   bones and joints\n"
    "                            cage       the DFFD cage's corners and edges\n"
    "                            unassigned control points in no wrinkle, ringed in magenta\n"
    "                                       (with controls: every point, those flagged)\n"
    "                            xray       translucent skin: what is inside shows\n"
    "                            heat:ID    the skin coloured by control point ID's influence\n"
    "  --out SHOT.png          where to write the picture (required)\n"
    "  --help                  show this help\n";

constexpr const char* kShowNames = "skin, wireframe, controls, wrinkles, skeleton, xray, heat:ID, cage, unassigned";

/// Adds one `--show` item to `layers`; throws UsageError naming the valid items.
void add_show_item(const std::string& item, ui::RigLayers& layers) {
  if (item == "skin") layers.skin = true;
  else if (item == "wireframe") layers.wireframe = true;
  else if (item == "controls") layers.controls = true;
  else if (item == "wrinkles") layers.wrinkles = true;
  else if (item == "skeleton") layers.skeleton = true;
  else if (item == "cage") layers.cage = true;
  else if (item == "unassigned") layers.unassigned = true;
  else if (item == "xray") layers.xray = true;
  else if (item.starts_with("heat:")) {
    const std::optional<int> id = parse_int(std::string_view(item).substr(5));
    if (!id) throw UsageError("--show " + item + ": expected heat:ID with ID a control point id, e.g. heat:130", kUsage);
    layers.heat_point = *id;
    layers.skin = true;  // the heat map colours the skin
  } else {
    throw UsageError("--show: unknown item \"" + item + "\"; valid items: " + kShowNames, kUsage);
  }
}

/// The layers of every `--show` (comma-separated items); just the skin when none is given.
ui::RigLayers parse_layers(const std::vector<std::string>& shows) {
  ui::RigLayers layers;
  if (shows.empty()) return layers;
  layers.skin = false;
  for (const std::string& show : shows) {
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = show.find(',', start);
      add_show_item(show.substr(start, comma - start), layers);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return layers;
}

struct ImageSize {
  int width = 800;
  int height = 600;
};

ImageSize image_size(const std::string& text) {
  constexpr int kMax = 8192;
  const auto size = parse_size(text, 1, kMax);
  if (!size)
    throw UsageError("--size " + text + ": expected WIDTHxHEIGHT in pixels, each 1 to " + std::to_string(kMax) +
                         ", e.g. 800x600",
                     kUsage);
  return {size->first, size->second};
}

view::NamedView parse_view(const std::string& name) {
  if (const auto v = view::parse_named_view(name)) return *v;
  std::string names;
  for (const std::string& n : view::named_view_names()) names += (names.empty() ? "" : ", ") + n;
  throw UsageError("--view: unknown view \"" + name + "\"; valid views: " + names, kUsage);
}

int run_render(std::span<const std::string> args) {
  std::vector<OptionSpec> options = pose_options();
  options.insert(options.end(), {{"size", true}, {"view", true}, {"show", true, true}, {"out", true}, {"help", false}});
  const ParsedArgs parsed = parse_args(args, options, kUsage);
  if (parsed.has("help")) {
    std::cout << kHelp;
    return 0;
  }
  if (parsed.positionals.size() != 1)
    throw UsageError(parsed.positionals.empty() ? "render: missing RIG.json" : "render: unexpected argument " + parsed.positionals[1], kUsage);
  const std::optional<std::string> out = parsed.value("out");
  if (!out) throw UsageError("render: missing --out SHOT.png", kUsage);
  if (!out->ends_with(".png")) throw UsageError("render: --out " + *out + ": the picture is written as PNG, name it .png", kUsage);
  const ImageSize size = parsed.value("size") ? image_size(*parsed.value("size")) : ImageSize{};
  const view::NamedView named_view = parse_view(parsed.value("view").value_or("three-quarter"));
  const ui::RigLayers layers = parse_layers(parsed.values("show"));

  const LoadedRig loaded = load_rig(parsed.positionals[0]);
  if (layers.heat_point && !loaded.rig.point_index(*layers.heat_point))
    throw InputError(loaded.path + ": --show heat:" + std::to_string(*layers.heat_point) + ": the rig has no control point " +
                     std::to_string(*layers.heat_point));
  const ResolvedPose pose = pose_from_args(parsed, loaded.rig, kUsage);
  std::optional<RigDeformer> rig;
  try {
    rig.emplace(loaded.rig, loaded.mesh.positions);
  } catch (const InputError& e) {
    throw InputError(loaded.path + ": " + e.what());
  }
  const ui::PosedRig posed = ui::pose_rig(*rig, pose.angles, layers.heat_point);
  const render::Scene scene = ui::rig_scene(*rig, loaded.mesh, posed, layers);
  const view::Camera camera = view::frame_box(view::bounds_of(posed.skin), named_view,
                                              static_cast<double>(size.width) / size.height);

  std::string backend;
  render::Image image;
  try {
    render::OffscreenRenderer renderer;
    backend = renderer.description();
    image = renderer.render(scene, camera, size.width, size.height);
  } catch (const render::GlError& e) {
    throw InputError("render: " + std::string(e.what()));  // every backend tried, each with its reason
  }
  render::write_png(image, *out);
  std::cout << "rendered " << size.width << "x" << size.height << " " << view::to_string(named_view) << " view ("
            << backend << "): wrote " << *out << "\n";
  return 0;
}

}  // namespace

const Command kRenderCommand{"render", "handrig render RIG.json [--pose P.json] [--set ...] [--size WxH] [--view NAME] [--show ITEMS] --out SHOT.png",
                             "render the posed rig to a PNG, no display needed", run_render};

}  // namespace handrig::app
