// `handrig morph RIG.json --set PARAM=VALUE ... --out NEW.rig.json`: a new rest hand from the
// morphology parameters, written as a rig and its mesh beside it.
#include <cstring>
#include <cstdio>
#include <filesystem>

#include "app/command_line.h"
#include "app/commands.h"
#include "mesh/mesh_io.h"
#include "rig/morphology.h"
#include "rig/rig_file.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage = "usage: handrig morph RIG.json --set PARAM=VALUE ... --out NEW.rig.json\n";

constexpr const char* kHelp =
    "Makes a new rest hand (paper section 3.3): the parameters move the control points and the\n"
    "joints, and DFFD carries the skin along. Writes the new rig and its mesh beside it (NEW.obj).\n"
    "\n"
    "parameters:\n"
    "  finger_length.NAME=F   NAME thumb, index, middle, ring or pinky: the digit's length times F\n"
    "  hand_thickness=F       the hand's thickness, palm to back, times F\n"
    "  thumb_spread=DEG       the thumb turned away from the palm by DEG degrees (-30..30)\n"
    "\n"
    "options:\n"
    "  --set PARAM=VALUE      one parameter (repeatable)\n"
    "  --out NEW.rig.json     where to write the new rig (required)\n"
    "  --help                 show this help\n";

const CommandSyntax kSyntax{
    "morph", kUsage, kHelp, {{"set", true, true}, {.name = "out", .takes_value = true, .required = "NEW.rig.json"}}, {"RIG.json"}};

/// NEW.rig.json -> NEW.obj, beside it.
std::string mesh_beside(const std::string& rig_path) {
  std::string base = std::filesystem::path(rig_path).filename().string();
  for (const char* suffix : {".rig.json", ".json"})
    if (base.size() > std::strlen(suffix) && base.ends_with(suffix)) {
      base.resize(base.size() - std::strlen(suffix));
      break;
    }
  return base + ".obj";
}

int run_morph(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  const std::optional<std::string> out = parsed.value("out");
  MorphParameters parameters;
  for (const std::string& set : parsed.values("set")) {
    const std::size_t equals = set.find('=');
    const std::optional<double> value =
        equals == std::string::npos || equals == 0 ? std::nullopt : parse_number(std::string_view(set).substr(equals + 1));
    if (!value) throw UsageError("--set " + set + ": expected PARAM=NUMBER, e.g. finger_length.middle=1.2", kUsage);
    parameters[set.substr(0, equals)] = *value;
  }
  if (parameters.empty()) throw UsageError("morph: give at least one --set PARAM=VALUE", kUsage);

  const LoadedRig loaded = load_rig(parsed.positionals[0]);
  MorphResult result = morph(loaded.rig, loaded.mesh, parameters);
  const std::string mesh_name = mesh_beside(*out);
  const std::filesystem::path mesh_path = std::filesystem::path(*out).parent_path() / mesh_name;
  result.rig.mesh_path = mesh_name;
  write_mesh(mesh_path.string(), result.mesh);
  save_rig(*out, result.rig);
  std::printf("morphed %zu control points and %zu joints: wrote %s and its mesh %s\n", result.rig.points.size(),
              result.rig.skeleton.size(), out->c_str(), mesh_path.string().c_str());
  return 0;
}

}  // namespace

const Command kMorphCommand{"morph", "handrig morph RIG.json --set PARAM=VALUE ... --out NEW.rig.json",
                            "make a new rest hand (finger length, thickness, thumb spread)", run_morph};

}  // namespace handrig::app
