// `handrig autorig MESH [--skeleton SKELETON.json] --out RIG.json`: the paper's rig, built from a
// hand mesh and its skeleton.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "dffd/error.h"
#include "mesh/mesh_io.h"
#include "rig/autorig.h"
#include "rig/default_skeleton_fit.h"
#include "rig/rig_file.h"
#include "rig/skeleton_file.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage = "usage: handrig autorig MESH [--skeleton SKELETON.json] --out RIG.json\n";

constexpr const char* kHelp =
    "usage: handrig autorig MESH [--skeleton SKELETON.json] --out RIG.json\n"
    "\n"
    "Rigs a right-hand mesh (OBJ, OFF, PLY, STL) as the paper does: for every bending joint a\n"
    "wrinkle line of constraint points around the joint with its axis points, standard points\n"
    "spawned over the segment it moves, an inflation point on the flexor side; the metacarpal\n"
    "wrinkles take the wrist's axis and share points. The skeleton file names the default hand's\n"
    "joints; without one, the default skeleton is fitted to the mesh (scale and orientation from its\n"
    "principal axes and fingertips), or the command says it cannot.\n"
    "\n"
    "options:\n"
    "  --skeleton FILE  the hand's skeleton (\"handrig-skeleton\")\n"
    "  --out RIG.json   where to write the rig (required); its mesh path is relative to it\n"
    "  --help           show this help\n";

const OptionSpec kOptions[] = {{"skeleton", true}, {"out", true}, {"help", false}};

int run_autorig(std::span<const std::string> args) {
  const ParsedArgs parsed = parse_args(args, kOptions, kUsage);
  if (parsed.has("help")) {
    std::cout << kHelp;
    return 0;
  }
  if (parsed.positionals.size() != 1)
    throw UsageError(parsed.positionals.empty() ? "autorig: missing MESH" : "autorig: unexpected argument " + parsed.positionals[1], kUsage);
  const std::optional<std::string> out = parsed.value("out");
  if (!out) throw UsageError("autorig: missing --out RIG.json", kUsage);
  const std::string mesh_file = parsed.positionals[0];

  const auto start = std::chrono::steady_clock::now();
  const Mesh mesh = read_mesh(mesh_file);
  const std::optional<std::string> skeleton_file = parsed.value("skeleton");
  const Skeleton skeleton = skeleton_file ? read_skeleton(*skeleton_file) : fit_default_skeleton(mesh, mesh_file);
  namespace fs = std::filesystem;
  const fs::path out_folder = fs::absolute(*out).parent_path();
  const std::string relative = fs::absolute(mesh_file).lexically_relative(out_folder).string();
  Rig rig;
  try {
    rig = autorig(mesh, skeleton, relative.empty() ? fs::absolute(mesh_file).string() : relative);
  } catch (const InputError& e) {
    // What autorig refuses is where the skeleton sits in the mesh, or which joints it has.
    const std::string source = skeleton_file ? *skeleton_file : "the skeleton fitted to " + mesh_file;
    throw InputError(source + ": cannot rig " + mesh_file + ": " + e.what());
  }
  check_rig_mesh(rig, mesh, *out);
  save_rig(*out, rig);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::size_t counts[3] = {0, 0, 0};
  for (const RigPoint& p : rig.points) ++counts[static_cast<int>(p.kind)];
  std::printf("rigged %zu vertices with %zu joints, %zu wrinkles, %zu control points (%zu standard, %zu constraint, %zu inflation) in %.1f s: wrote %s\n",
              mesh.vertex_count(), rig.skeleton.size(), rig.wrinkles.size(), rig.points.size(), counts[0], counts[1],
              counts[2], seconds, out->c_str());
  return 0;
}

}  // namespace

const Command kAutorigCommand{"autorig", "handrig autorig MESH [--skeleton SKELETON.json] --out RIG.json",
                              "rig a hand mesh automatically (wrinkles, control points)", run_autorig};

}  // namespace handrig::app
