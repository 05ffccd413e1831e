// `handrig render RIG.json [--pose P.json] [--set JOINT.DOF=DEG ...] [--size WxH] [--view NAME]
// [--show ITEMS] --out SHOT.png`: a picture of the posed rig, without a display; with
// `--animation A.json` and/or `--turntable`, frames (numbered PNGs or a movie through ffmpeg).
#include <iostream>
#include <memory>

#include "app/command_line.h"
#include "app/commands.h"
#include "app/frame_sink.h"
#include "app/frozen_rig.h"
#include "app/render_frames.h"
#include "app/pose_args.h"
#include "dffd/error.h"
#include "mesh/mesh_io.h"
#include "render/offscreen.h"
#include "render/skin_texture.h"
#include "rig/rig_deformer.h"
#include "rig/animation.h"
#include "rig/rig_file.h"
#include "ui/posed_rig.h"
#include "view/camera.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage =
    "usage: handrig render RIG.json [--pose POSE.json] [--set JOINT.DOF=DEG ...] [--size WxH] [--view NAME]\n"
    "                      [--show skin,wireframe,controls,wrinkles,skeleton,cage,unassigned,xray,texture,\n"
    "                      heat:ID] [--frame posed|rest] --out SHOT.png\n"
    "       handrig render RIG.json [pose options] [--animation A.json] [--turntable] [--frames N] [--fps F]\n"
    "                      --out FRAMES/%04d.png|CLIP.mp4\n";

constexpr const char* kHelp =
    "Poses the rig (as `handrig pose` does) and renders it to a PNG without a display: EGL\n"
    "surfaceless, or OSMesa when EGL is unavailable (HANDRIG_GL_BACKEND=egl|osmesa chooses).\n"
    "The camera frames the posed skin from the named view.\n"
    "\n"
    "With --animation or --turntable it renders frames instead: the animation (handrig-animation)\n"
    "sampled at each frame time k / fps, k = 0 .. duration * fps, its tracks laid over the pose the\n"
    "pose options ask for; a turntable turns the camera once about the vertical over the frames. The\n"
    "camera then frames the rest skin (it holds still; --frame posed frames each frame). --out is a\n"
    "PNG pattern with one %d (frames numbered from 0, folders made) or a movie (.mp4, .mov, .webm,\n"
    ".mkv) encoded by ffmpeg through a pipe. A progress bar goes to stderr.\n"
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
    "                            texture    the mesh file's base-colour texture on the skin (glTF, FBX)\n"
    "                            heat:ID    the skin coloured by control point ID's influence\n"
    "  --frame posed|rest      what the camera frames: the posed skin (default for a picture) or\n"
    "                          the rest skin (default for frames)\n"
    "  --animation A.json      render the animation's frames\n"
    "  --turntable             the camera turns once about the hand over the frames\n"
    "  --frames N              the turntable's frames without an animation (default 72)\n"
    "  --fps F                 frames a second (default: the animation's, else 30)\n"
    "  --out SHOT.png          where to write the picture (required); for frames a pattern or movie\n"
    "  --help                  show this help\n";

constexpr const char* kShowNames = "skin, wireframe, controls, wrinkles, skeleton, xray, heat:ID, cage, unassigned, texture";

/// The rig's mesh file's base-colour texture; InputError when it has none (or no uvs).
std::shared_ptr<const render::Image> base_colour(const LoadedRig& loaded) {
  auto texture = render::base_colour_texture(loaded.base_colour.get(), loaded.mesh);
  if (!texture) throw InputError(loaded.mesh_file + ": --show texture: the mesh has no base-colour texture with uvs");
  return texture;
}

/// Adds one `--show` item to `layers`; throws UsageError naming the valid items.
void add_show_item(const std::string& item, ui::RigLayers& layers) {
  if (item == "skin") layers.skin = true;
  else if (item == "wireframe") layers.wireframe = true;
  else if (item == "controls") layers.controls = true;
  else if (item == "wrinkles") layers.wrinkles = true;
  else if (item == "skeleton") layers.skeleton = true;
  else if (item == "cage") layers.cage = true;
  else if (item == "texture") layers.texture = true;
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

/// What --animation, --turntable, --frames and --fps ask for.
FramesRequest frames_request(const ParsedArgs& parsed, const LoadedRig& loaded, const ui::RigLayers& layers, int width, int height,
                             view::NamedView named_view, bool frame_rest, const std::string& out) {
  FramesRequest request;
  if (const auto path = parsed.value("animation")) request.animation = read_animation(*path, &loaded.rig.skeleton);
  request.base_pose = requested_pose(parsed, loaded.rig, kUsage);
  request.turntable = parsed.has("turntable");
  if (const auto n = parsed.value("frames")) {
    const std::optional<int> count = parse_int(*n);
    if (!count || *count < 1 || *count > 100000) throw UsageError("--frames " + *n + ": expected a whole number from 1 to 100000", kUsage);
    if (request.animation) throw UsageError("--frames goes with --turntable alone: an animation has its own frames", kUsage);
    request.turntable_frames = *count;
  }
  if (const auto f = parsed.value("fps")) {
    const std::optional<double> fps = parse_number(*f);
    if (!fps || !(*fps > 0) || *fps > 1000) throw UsageError("--fps " + *f + ": expected frames a second, more than 0 and at most 1000", kUsage);
    request.fps = *fps;
  }
  request.frame_rest = frame_rest;
  request.width = width, request.height = height;
  request.view = named_view;
  request.layers = layers;
  if (layers.texture) request.texture = base_colour(loaded);
  request.out = out;
  return request;
}

const CommandSyntax kSyntax{"render",
                            kUsage,
                            kHelp,
                            with_pose_options({{"size", true},
                                               {"view", true},
                                               {"show", true, true},
                                               {.name = "out", .takes_value = true, .required = "SHOT.png"},
                                               {"frame", true},
                                               {"animation", true},
                                               {"turntable", false},
                                               {"frames", true},
                                               {"fps", true}}),
                            {"RIG.json"}};

int run_render(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  const std::optional<std::string> out = parsed.value("out");
  const bool frames = parsed.value("animation") || parsed.has("turntable");
  if (!frames && !out->ends_with(".png")) throw UsageError("render: --out " + *out + ": the picture is written as PNG, name it .png", kUsage);
  if (frames && !FrameSink::is_movie(*out) && out->find('%') == std::string::npos)
    throw UsageError("render: --out " + *out + ": frames need a pattern with %d (e.g. frames/%04d.png) or a movie (.mp4)", kUsage);
  if (!frames && (parsed.value("frames") || parsed.value("fps")))
    throw UsageError("render: --frames and --fps go with --animation or --turntable", kUsage);
  const std::string frame = parsed.value("frame").value_or(frames ? "rest" : "posed");
  if (frame != "rest" && frame != "posed") throw UsageError("render: --frame " + frame + ": expected posed or rest", kUsage);
  const ImageSize size = parsed.value("size") ? image_size(*parsed.value("size")) : ImageSize{};
  const view::NamedView named_view = parse_view(parsed.value("view").value_or("three-quarter"));
  const ui::RigLayers layers = parse_layers(parsed.values("show"));

  const LoadedRig loaded = load_rig(parsed.positionals[0]);
  if (layers.heat_point && !loaded.rig.point_index(*layers.heat_point))
    throw InputError(loaded.path + ": --show heat:" + std::to_string(*layers.heat_point) + ": the rig has no control point " +
                     std::to_string(*layers.heat_point));
  std::optional<FramesRequest> request;
  if (frames) request = frames_request(parsed, loaded, layers, size.width, size.height, named_view, frame == "rest", *out);
  const ResolvedPose pose = pose_from_args(parsed, loaded.rig, kUsage);
  const RigDeformer rig = frozen_rig(loaded);
  if (request) {
    try {
      render::OffscreenRenderer renderer;
      const int count = render_frames(loaded, rig, *request, renderer);
      std::cout << "rendered " << count << " frames " << size.width << "x" << size.height << " " << view::to_string(named_view)
                << " view at " << frame_rate(*request) << " fps (" << renderer.description() << "): wrote " << *out << "\n";
    } catch (const render::GlError& e) {
      throw InputError("render: " + std::string(e.what()));
    }
    return 0;
  }
  const ui::PosedRig posed = ui::pose_rig(rig, pose.angles, layers.heat_point);
  render::Scene scene = ui::rig_scene(rig, loaded.mesh, posed, layers);
  if (layers.texture) scene.skin.texture = base_colour(loaded);
  const view::Camera camera = view::frame_box(view::bounds_of(frame == "rest" ? loaded.mesh.positions : posed.skin), named_view,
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

const Command kRenderCommand{"render", "handrig render RIG.json [--pose P.json] [--set ...] [--size WxH] [--view NAME] [--show ITEMS] [--animation A.json] [--turntable] --out SHOT.png|FRAMES/%04d.png|CLIP.mp4",
                             "render the posed rig to a PNG, no display needed", run_render};

}  // namespace handrig::app
