// `handrig skeleton MESH [--mesh NAME] [--fit] [--joint-map MAP.json] --out SKELETON.json`: the
// skeleton autorig would use for a mesh — the file's own, mapped onto the hand's joints, or the
// default one fitted — written so that a user can inspect and edit it.
#include <cstdio>

#include "app/command_line.h"
#include "app/commands.h"
#include "exchange/hand_import.h"
#include "rig/skeleton_file.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage = "usage: handrig skeleton MESH [--mesh NAME] [--fit] [--joint-map MAP.json] --out SKELETON.json\n";

constexpr const char* kHelp =
    "Writes the hand skeleton autorig would use for MESH: the file's own (glTF/FBX joints mapped onto\n"
    "the default hand's names, DOF axes derived from the geometry), or with --fit (or when the file\n"
    "has none) the default skeleton fitted to the mesh. The skeleton is checked as autorig checks it.\n"
    "\n"
    "options:\n"
    "  --mesh NAME        the mesh to take from a file that holds several\n"
    "  --fit              ignore the file's skeleton and fit the default one\n"
    "  --joint-map FILE   the file's joint names -> the hand's (\"handrig-joint-map\")\n"
    "  --out FILE         where to write the skeleton (required)\n"
    "  --help             show this help\n";

const CommandSyntax kSyntax{"skeleton",
                            kUsage,
                            kHelp,
                            {{"mesh", true}, {"fit", false}, {"joint-map", true}, {.name = "out", .takes_value = true, .required = "SKELETON.json"}},
                            {"MESH"}};

int run_skeleton(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  const std::optional<std::string> out = parsed.value("out");
  exchange::HandImportOptions options;
  options.mesh_name = parsed.value("mesh").value_or("");
  options.fit = parsed.has("fit");
  options.joint_map = parsed.value("joint-map");
  const exchange::ImportedHand hand = exchange::import_hand(parsed.positionals[0], options);
  for (const std::string& note : hand.notes) std::printf("note: %s\n", note.c_str());
  save_skeleton(*out, hand.skeleton);
  std::printf("skeleton: %s, %zu joints: wrote %s\n", hand.skeleton_from.c_str(), hand.skeleton.size(), out->c_str());
  return 0;
}

}  // namespace

const Command kSkeletonCommand{"skeleton", "handrig skeleton MESH [--mesh NAME] [--fit] [--joint-map M.json] --out S.json",
                               "the hand skeleton read from a mesh file, or fitted", run_skeleton};

}  // namespace handrig::app
