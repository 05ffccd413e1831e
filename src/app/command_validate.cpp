// `handrig validate RIG.json`: checks a rig file and its mesh, prints a one-line summary.
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "dffd/error.h"
#include "rig/hand_checks.h"
#include "rig/posing.h"
#include "rig/rig_file.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage = "usage: handrig validate RIG.json\n";

constexpr const char* kHelp =
    "Checks a rig file (\"handrig-rig\") and its mesh: syntax, types, references between control\n"
    "points, joints and wrinkles, cycles, axes, constraint points on their vertices, the mesh.\n"
    "Prints one line: joints, wrinkles, control points by kind, mesh vertices; exit status 0.\n"
    "On the first error, prints it (file, JSON pointer, problem) and exits with status 1.\n"
    "A hand's skeleton must have the default hand's joints, DOFs named flex, abduct or deviation,\n"
    "flex axes that curl the digits towards the palm, and (closed skin) its joints inside the skin.\n"
    "Notes (welded seams, an open skin, extra joints) and warnings (a point in no wrinkle away from the root, a point claimed by two unrelated\n"
    "joints) are printed to stderr but do not fail.\n";

const CommandSyntax kSyntax{"validate", kUsage, kHelp, {}, {"RIG.json"}};

int run_validate(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  const LoadedRig loaded = load_rig(parsed.positionals[0]);
  const Rig& rig = loaded.rig;
  // A hand (it has a wrist): the default hand's joints, DOF names, flex axes, joints in the skin.
  // Any rig: DOF names posing can address.
  HandFindings findings;
  if (rig.skeleton.find("wrist")) {
    findings = check_hand_skeleton(rig.skeleton, rig.left);
    if (findings.errors.empty()) {
      const HandFindings skin = check_hand_skin(loaded.mesh, rig.skeleton);
      findings.errors = skin.errors;
      findings.notes.insert(findings.notes.end(), skin.notes.begin(), skin.notes.end());
    }
  } else {
    for (const Joint& j : rig.skeleton.joints())
      for (const Dof& d : j.dofs)
        if (d.name != "flex" && d.name != "abduct" && d.name != "deviation")
          findings.errors.push_back("joint " + j.name + ": DOF \"" + d.name + "\" is none of flex, abduct, deviation");
  }
  if (!findings.errors.empty()) throw InputError(loaded.path + ": /skeleton: " + joined_errors(findings));
  for (const std::string& note : findings.notes) std::cerr << loaded.path << ": note: " << note << "\n";
  for (const std::string& warning : assign_point_motions(rig).warnings)
    std::cerr << loaded.path << ": warning: " << warning << "\n";
  std::size_t counts[3] = {0, 0, 0};
  for (const RigPoint& p : rig.points) ++counts[static_cast<int>(p.kind)];
  std::cout << loaded.path << ": valid: " << rig.skeleton.size() << " joints, " << rig.wrinkles.size() << " wrinkles, "
            << rig.points.size() << " control points (" << counts[0] << " standard, " << counts[1] << " constraint, "
            << counts[2] << " inflation), mesh " << loaded.mesh_file << " with " << loaded.mesh.vertex_count()
            << " vertices\n";
  return 0;
}

}  // namespace

const Command kValidateCommand{"validate", "handrig validate RIG.json", "check a rig file and its mesh", run_validate};

}  // namespace handrig::app
