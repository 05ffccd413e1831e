// `handrig pose RIG.json [--pose P.json] [--set JOINT.DOF=DEG ...] --out OUT.obj`: the posed skin.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "app/frozen_rig.h"
#include "app/pose_args.h"
#include "editor/rig_export.h"
#include "mesh/mesh_io.h"
#include "mesh/normals.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage = "usage: handrig pose RIG.json [--pose POSE.json] [--set JOINT.DOF=DEG ...] --out OUT.obj\n";

constexpr const char* kHelp =
    "Poses the rig and writes the deformed skin, with the rig mesh's vertex order, faces and\n"
    "texture coordinates (normals, if the mesh has them, are recomputed). The pose is the rig's\n"
    "stored pose, or POSE.json (\"handrig-pose\"), with each --set on top. Angles are in degrees;\n"
    "one outside its joint's limits is clamped, with a warning.\n"
    "\n"
    "options:\n"
    "  --pose POSE.json        the pose to start from\n"
    "  --set JOINT.DOF=DEG     one angle, e.g. --set index_pip.flex=90 (repeatable)\n"
    "  --out OUT.obj           where to write the posed mesh (.obj, .off, .ply, .stl, or glTF 2.0:\n"
    "                          .glb, .gltf; required)\n"
    "  --units m|cm            units of a glTF file (default m, glTF's; converted from the rig's units)\n"
    "  --help                  show this help\n";

const CommandSyntax kSyntax{"pose", kUsage, kHelp,
                            with_pose_options({{.name = "out", .takes_value = true, .required = "OUT.obj"}, {"units", true}}), {"RIG.json"}};

int run_pose(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  const std::optional<std::string> out = parsed.value("out");

  const bool gltf = out->ends_with(".glb") || out->ends_with(".gltf");
  const std::string units = parsed.value("units").value_or("m");
  if (units != "m" && units != "cm") throw UsageError("pose: --units must be m or cm", kUsage);
  if (parsed.has("units") && !gltf) throw UsageError("pose: --units is for glTF output (.glb, .gltf)", kUsage);

  const auto start = std::chrono::steady_clock::now();
  LoadedRig loaded = load_rig(parsed.positionals[0]);
  const ResolvedPose pose = pose_from_args(parsed, loaded.rig, kUsage);
  const auto frozen = std::chrono::steady_clock::now();
  const RigDeformer rig = frozen_rig(loaded, PoseEvaluation::Rows);  // one pose
  const auto posed = std::chrono::steady_clock::now();
  Mesh mesh = std::move(loaded.mesh);
  mesh.positions = rig.pose(pose.angles);
  refresh_normals(mesh);
  const auto done = std::chrono::steady_clock::now();
  if (gltf)
    export_posed_gltf(mesh, *out, (units == "m" ? 0.01 : 1.0) * centimetres_per_unit(loaded.rig.units));
  else
    write_mesh(*out, mesh);

  const auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  char summary[512];
  std::snprintf(summary, sizeof summary, "posed %zu vertices (load %.0f ms, freeze %.0f ms, deform %.1f ms): wrote %s\n",
                mesh.vertex_count(), ms(start, frozen), ms(frozen, posed), ms(posed, done), out->c_str());
  std::cout << summary;
  return 0;
}

}  // namespace

const Command kPoseCommand{"pose", "handrig pose RIG.json [--pose P.json] [--set J.DOF=DEG ...] --out OUT.obj",
                           "pose a rig and write the deformed skin", run_pose};

}  // namespace handrig::app
