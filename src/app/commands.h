#pragma once
// The subcommands of `handrig` (DESIGN.md §5), one file each. main.cpp dispatches to them.
#include <span>
#include <string>

namespace handrig::app {

/// One subcommand: its name, a one-line usage and summary for `handrig --help`, and its entry
/// point. `run` gets the words after the name; it returns the exit status and throws UsageError
/// (status 2) or InputError (status 1), which main() reports.
struct Command {
  const char* name;
  const char* usage;    ///< e.g. "handrig deform JOB.json --out OUT.obj"
  const char* summary;  ///< what it does, one line
  int (*run)(std::span<const std::string> args);
};

/// `handrig deform JOB.json --out OUT.obj` (command_deform.cpp).
extern const Command kDeformCommand;
/// `handrig pose RIG.json [--pose P.json] [--set JOINT.DOF=DEG ...] --out OUT.obj` (command_pose.cpp).
extern const Command kPoseCommand;
/// `handrig autorig MESH [--skeleton SKELETON.json] --out RIG.json` (command_autorig.cpp).
extern const Command kAutorigCommand;
/// `handrig morph RIG.json --set PARAM=VALUE ... --out NEW.rig.json` (command_morph.cpp).
extern const Command kMorphCommand;
/// `handrig make-hand [--resolution N] --out HAND.obj [--skeleton S.json]` (command_make_hand.cpp).
extern const Command kMakeHandCommand;
/// `handrig validate RIG.json` (command_validate.cpp).
extern const Command kValidateCommand;
extern const Command kScriptCommand;  ///< `handrig script SCRIPT.txt [RIG.json]` (command_script.cpp).
extern const Command kRomCommand;  ///< `handrig rom RIG.json ...`: the range-of-motion check (command_rom.cpp).
extern const Command kSkeletonCommand;  ///< `handrig skeleton MESH ... --out S.json` (command_skeleton.cpp).
extern const Command kRenderCommand;  ///< `handrig render RIG.json ... --out SHOT.png` (command_render.cpp).

/// `handrig quality RIG.json ...`: DFFD against LBS and DQS, measured (command_quality.cpp).
extern const Command kQualityCommand;

/// `handrig export RIG.json --out HAND.glb ...` (command_export.cpp).
extern const Command kExportCommand;

}  // namespace handrig::app
