// `handrig export RIG.json --out HAND.glb [--influences 4|8] [--correctives N]
// [--animation A.json ...] [--units m|cm] [--json REPORT.json]`: the rig as glTF 2.0 for engines.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "bake/bake_json.h"
#include "dffd/error.h"
#include "editor/rig_export.h"
#include "mesh/atomic_file.h"
#include "rig/rig_file.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage =
    "usage: handrig export RIG.json --out HAND.glb [--influences 4|8] [--correctives N] [--animation A.json ...]\n"
    "                      [--units m|cm] [--json REPORT.json]\n";

constexpr const char* kHelp =
    "Writes the rig as glTF 2.0 (.glb binary, or .gltf) for engines that run linear blend skinning\n"
    "(LBS) and morph targets instead of DFFD: the rest skin (vertex order of the rig's mesh, split\n"
    "only where a position has several uv/normal pairs), the skeleton as a joint hierarchy under a\n"
    "root joint 'forearm', LBS weights fitted to the DFFD over sample poses, N pose-corrective morph\n"
    "targets with their joint-angle-to-weight tables in the mesh node's extras, and each animation\n"
    "file (\"handrig-animation\") as a glTF animation whose morph weights are baked per frame.\n"
    "Prints the error against the DFFD skin on random poses not fitted to: the fitted LBS alone,\n"
    "with the correctives, and LBS with distance weights.\n"
    "\n"
    "options:\n"
    "  --out HAND.glb          the file to write (required)\n"
    "  --influences 4|8        joints per vertex (default 4)\n"
    "  --correctives N         morph targets in all (default 32; 0: none)\n"
    "  --animation A.json      an animation to add (repeatable)\n"
    "  --units m|cm            units of the file (default m, glTF's; converted from the rig's units)\n"
    "  --json REPORT.json      also write the error report as JSON\n"
    "  --help                  show this help\n";

const CommandSyntax kSyntax{"export",
                            kUsage,
                            kHelp,
                            {{.name = "out", .takes_value = true, .required = "HAND.glb"},
                             {"influences", true},
                             {"correctives", true},
                             {"animation", true, true},
                             {"units", true},
                             {"json", true}},
                            {"RIG.json"}};

void print_table(const BakeReport& r, int influences, int correctives, double mm_per_unit) {
  char line[256];
  std::printf("error against the DFFD skin on %d held-out random poses (%d sample poses fitted), mm:\n", r.held_out_poses,
              r.sample_poses);
  std::printf("  %-40s %9s %9s\n", "", "mean", "worst");
  const auto row = [&](const std::string& name, const SkinError& e) {
    std::snprintf(line, sizeof line, "  %-40s %9.3f %9.3f\n", name.c_str(), e.mean * mm_per_unit, e.worst * mm_per_unit);
    std::cout << line;
  };
  row("(a) fitted LBS, " + std::to_string(influences) + " joints", r.fitted);
  row("(b) fitted LBS + " + std::to_string(correctives) + " correctives", r.corrected);
  if (r.distance)
    row("(c) LBS, distance weights (4 joints)", *r.distance);
  else
    std::cout << "  (c) LBS, distance weights: none (the skeleton's bones do not fit the skin)\n";
}

int run_export(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  const std::optional<std::string> out = parsed.value("out");
  if (!out->ends_with(".glb") && !out->ends_with(".gltf")) throw UsageError("export: --out must end in .glb or .gltf", kUsage);
  RigExportOptions options;
  if (const auto v = parsed.value("influences")) {
    const std::optional<int> n = parse_int(*v);
    if (!n || (*n != 4 && *n != 8)) throw UsageError("export: --influences must be 4 or 8", kUsage);
    options.influences = *n;
  }
  if (const auto v = parsed.value("correctives")) {
    const std::optional<int> n = parse_int(*v);
    if (!n || *n < 0 || *n > 1000) throw UsageError("export: --correctives must be an integer from 0 to 1000", kUsage);
    options.correctives = *n;
  }
  const std::string units = parsed.value("units").value_or("m");
  if (units != "m" && units != "cm") throw UsageError("export: --units must be m or cm", kUsage);
  options.animation_files = parsed.values("animation");

  const auto start = std::chrono::steady_clock::now();
  const LoadedRig loaded = load_rig(parsed.positionals[0]);
  const double cm_per_unit = centimetres_per_unit(loaded.rig.units);
  options.scale = (units == "m" ? 0.01 : 1.0) * cm_per_unit;
  const RigExportResult result = export_rig_gltf(loaded.rig, loaded.mesh, *out, options);
  const BakeReport& r = result.bake.report;
  print_table(r, options.influences, static_cast<int>(result.bake.skin.correctives.size()), 10 * cm_per_unit);
  if (const auto json = parsed.value("json"))
    write_atomically(*json, bake_report_json(r, options.influences, static_cast<int>(result.bake.skin.correctives.size()),
                                        loaded.rig.units.empty() ? "cm" : loaded.rig.units, 10 * cm_per_unit));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("exported %zu vertices, %zu joints, %zu correctives, %d animations in %.1f s: wrote %s (units %s)\n",
              loaded.mesh.vertex_count(), loaded.rig.skeleton.size() + 1, result.bake.skin.correctives.size(),
              result.animations, seconds, out->c_str(), units.c_str());
  return 0;
}

}  // namespace

const Command kExportCommand{"export",
                             "handrig export RIG.json --out HAND.glb [--influences 4|8] [--correctives N] [--animation A.json ...]",
                             "bake the DFFD into LBS weights and correctives, write glTF 2.0", run_export};

}  // namespace handrig::app
