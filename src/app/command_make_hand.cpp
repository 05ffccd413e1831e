// `handrig make-hand [--resolution N] --out HAND.obj [--skeleton HAND.skeleton.json]`: the
// procedural right hand and its default skeleton (assets/hand.obj, assets/hand.skeleton.json).
#include <chrono>
#include <cstdio>

#include "app/command_line.h"
#include "app/commands.h"
#include "mesh/hand_generator.h"
#include "mesh/mesh_io.h"
#include "rig/hand_skeleton.h"
#include "rig/skeleton_file.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage = "usage: handrig make-hand [--resolution N] --out HAND.obj [--skeleton HAND.skeleton.json]\n";

constexpr const char* kHelp =
    "Generates the bundled adult right hand (centimetres; wrist cut at y = 0, fingers along +y, palm\n"
    "facing -z, thumb on -x) as a closed triangle mesh, and writes its default skeleton (DESIGN.md\n"
    "section 3) as a skeleton file. Deterministic: the same resolution gives the same files.\n"
    "The bundled assets are: handrig make-hand --out assets/hand.obj --skeleton assets/hand.skeleton.json\n"
    "\n"
    "options:\n"
    "  --resolution N   0 (default: 15k-40k vertices) to 3; each step has about 4x the vertices\n"
    "  --out HAND.obj   where to write the mesh (.obj, .off, .ply, .stl; required)\n"
    "  --skeleton FILE  where to write the skeleton file\n"
    "  --help           show this help\n";

const CommandSyntax kSyntax{
    "make-hand", kUsage, kHelp, {{"resolution", true}, {.name = "out", .takes_value = true, .required = "HAND.obj"}, {"skeleton", true}}};

int run_make_hand(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  const std::optional<std::string> out = parsed.value("out");
  HandOptions options;
  if (const auto r = parsed.value("resolution")) {
    if (r->size() != 1 || (*r)[0] < '0' || (*r)[0] > '3') throw UsageError("make-hand: --resolution must be 0 to 3, got " + *r, kUsage);
    options.resolution = (*r)[0] - '0';
  }
  const auto start = std::chrono::steady_clock::now();
  const Hand hand = make_hand(options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_mesh(*out, hand.mesh);
  std::printf("made a hand of %zu vertices and %zu triangles in %.1f s: wrote %s\n", hand.mesh.vertex_count(),
              hand.mesh.face_count(), seconds, out->c_str());
  if (const auto skeleton = parsed.value("skeleton")) {
    save_skeleton(*skeleton, hand_skeleton(hand.joints));
    std::printf("wrote its skeleton of %zu joints to %s\n", hand.joints.size(), skeleton->c_str());
  }
  return 0;
}

}  // namespace

const Command kMakeHandCommand{"make-hand", "handrig make-hand [--resolution N] --out HAND.obj [--skeleton S.json]",
                               "generate the bundled hand mesh and its default skeleton", run_make_hand};

}  // namespace handrig::app
