// `handrig deform JOB.json --out OUT.obj`: DFFD of any mesh with free control points.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "mesh/mesh_io.h"
#include "rig/dffd_job.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage = "usage: handrig deform JOB.json --out OUT.obj\n";

constexpr const char* kHelp =
    "Deforms the job's mesh by Dirichlet free-form deformation with the job's control points\n"
    "(a \"handrig-dffd-job\" JSON file) and writes the result. The output format follows the\n"
    "extension of OUT (.obj, .off, .ply, .stl); vertex order and faces are kept.\n"
    "\n"
    "options:\n"
    "  --out OUT.obj   where to write the deformed mesh (required)\n"
    "  --help          show this help\n";

const CommandSyntax kSyntax{"deform", kUsage, kHelp, {{.name = "out", .takes_value = true, .required = "OUT.obj"}}, {"JOB.json"}};

int run_deform(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  const std::string out = *parsed.value("out");

  const auto start = std::chrono::steady_clock::now();
  const DffdJob job = read_dffd_job(parsed.positionals[0]);
  const Mesh deformed = run_dffd_job(job);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_mesh(out, deformed);

  char summary[512];
  std::snprintf(summary, sizeof summary,
                "deformed %zu vertices with %zu control points, degree %d, cage %s, in %.3f s: wrote %s\n",
                deformed.vertex_count(), job.controls.size(), job.options.degree,
                job.options.cage.enabled ? "box" : "none", seconds, out.c_str());
  std::cout << summary;
  return 0;
}

}  // namespace

const Command kDeformCommand{"deform", "handrig deform JOB.json --out OUT.obj",
                             "deform a mesh with free control points (a DFFD job file)", run_deform};

}  // namespace handrig::app
