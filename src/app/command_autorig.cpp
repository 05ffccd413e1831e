// `handrig autorig MESH [--mesh NAME] [--skeleton S.json | --fit] [--joint-map M.json] --out RIG.json`:
// the paper's rig, built from a hand mesh and its skeleton (exchange/hand_import.h).
#include <malloc.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "app/command_line.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "dffd/error.h"
#include "exchange/hand_import.h"
#include "rig/autorig.h"
#include "rig/rig_file.h"

namespace handrig::app {
namespace {

constexpr const char* kUsage =
    "usage: handrig autorig MESH [--mesh NAME] [--skeleton SKELETON.json | --fit] [--joint-map MAP.json] [--no-repair] [--knuckles] [--calibrate-inflation] --out RIG.json\n";

constexpr const char* kHelp =
    "Rigs a hand mesh (glTF .glb/.gltf, FBX, Collada, OBJ, OFF, PLY, STL), right or left, as the paper\n"
    "does: for every bending joint a wrinkle line of constraint points around the joint with its axis\n"
    "points, standard points spawned over the segment it moves, an inflation point on the flexor side;\n"
    "the metacarpal wrinkles take the wrist's axis and share points. The skeleton: a skeleton file's;\n"
    "else the file's own (glTF/FBX joints, named as OpenXR/WebXR, Mixamo, Unreal or Rigify name them,\n"
    "or mapped with --joint-map); else the default skeleton fitted to the mesh. Seams split by uvs or\n"
    "normals are welded (equal positions) and always move together; an open mesh is rigged as it is.\n"
    "A repair pass then freezes the rig and adds, for every vertex beyond the webs that takes weight\n"
    "from a point of another digit, of a segment two joints away, or from a point that stays still,\n"
    "a point of its own segment between them (a line each on stdout), and takes back any such point\n"
    "that would itself pull another digit's skin or webs along. Progress is shown on stderr.\n"
    "\n"
    "options:\n"
    "  --mesh NAME        the mesh to take from a file that holds several (default: the skinned one)\n"
    "  --skeleton FILE    the hand's skeleton (\"handrig-skeleton\")\n"
    "  --fit              ignore the file's skeleton and fit the default one\n"
    "  --joint-map FILE   the file's joint names -> the hand's (\"handrig-joint-map\")\n"
    "  --no-repair        skip the repair pass (above)\n"
    "  --repair           run it (the default; kept for scripts)\n"
    "  --knuckles         an inflation point over the back of each MCP, turned by half its angle\n"
    "                     (off by default)\n"
    "  --calibrate-inflation  bend each joint to 45 and 90 degrees and solve its inflation curve so\n"
    "                     that the bent segments keep their volume, as handrig quality measures it\n"
    "                     (a line per joint and angle on stdout; off by default)\n"
    "  --out RIG.json     where to write the rig (required); its mesh path is relative to it\n"
    "  --help             show this help\n";

/// Wall and processor time (all threads) of each stage, in the order they came: printed at the end
/// so that the cost of each is seen on any machine, whatever its load.
class StageTimes {
 public:
  void start(const std::string& stage) {
    if (!stages_.empty() && stages_.back().name == stage) return;
    close();
    stages_.push_back({stage, std::chrono::steady_clock::now(), std::clock(), 0, 0});
  }
  void close() {
    if (stages_.empty() || stages_.back().open == false) return;
    Stage& s = stages_.back();
    s.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.wall_start).count();
    s.cpu = static_cast<double>(std::clock() - s.cpu_start) / CLOCKS_PER_SEC;
    s.open = false;
  }
  std::string text() const {
    std::string out;
    char buffer[160];
    for (const Stage& s : stages_) {
      std::snprintf(buffer, sizeof buffer, "%s%s %.2f s (%.2f s CPU)", out.empty() ? "" : ", ", s.name.c_str(), s.wall, s.cpu);
      out += buffer;
    }
    return out;
  }

 private:
  struct Stage {
    std::string name;
    std::chrono::steady_clock::time_point wall_start;
    std::clock_t cpu_start;
    double wall, cpu;
    bool open = true;
  };
  std::vector<Stage> stages_;
};

const CommandSyntax kSyntax{"autorig",
                            kUsage,
                            kHelp,
                            {{"skeleton", true},
                             {"mesh", true},
                             {"fit", false},
                             {"joint-map", true},
                             {.name = "out", .takes_value = true, .required = "RIG.json"},
                             {"repair", false},
                             {"no-repair", false},
                             {"knuckles", false},
                             {"calibrate-inflation", false}},
                            {"MESH"}};

int run_autorig(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  const std::optional<std::string> out = parsed.value("out");
  if (parsed.has("fit") && parsed.has("skeleton")) throw UsageError("autorig: --fit and --skeleton exclude each other", kUsage);
  const std::string mesh_file = parsed.positionals[0];

  // The rig is built from many vertex-sized arrays, made and dropped stage after stage. glibc
  // would map each large one afresh and unmap it when freed, and every first touch of a page is a
  // fault (on the 1.7M hand, a sixth of the run's processor time): kept on the heap and not given
  // back until the command ends, their pages are reused instead.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
  const auto start = std::chrono::steady_clock::now();
  ProgressBar bar("autorig", false);
  StageTimes times;
  times.start("mesh read and checks");
  exchange::HandImportOptions options;
  options.mesh_name = parsed.value("mesh").value_or("");
  options.skeleton = parsed.value("skeleton");
  options.fit = parsed.has("fit");
  options.joint_map = parsed.value("joint-map");
  const exchange::ImportedHand hand = exchange::import_hand(mesh_file, options);
  for (const std::string& note : hand.notes) std::printf("note: %s\n", note.c_str());
  std::printf("skeleton: %s\n", hand.skeleton_from.c_str());
  namespace fs = std::filesystem;
  const fs::path out_folder = fs::absolute(*out).parent_path();
  const std::string relative = fs::absolute(mesh_file).lexically_relative(out_folder).string();
  AutorigOptions rig_options;
  rig_options.tips = hand.tips;
  if (parsed.has("repair") && parsed.has("no-repair")) throw UsageError("autorig: --repair and --no-repair exclude each other", kUsage);
  if (parsed.has("no-repair")) rig_options.repair_rounds = 0;
  if (parsed.has("knuckles")) rig_options.knuckle_reach = kKnuckleReach;
  rig_options.calibrate_inflation = parsed.has("calibrate-inflation");
  rig_options.progress = [&bar, &times](double done, const std::string& stage) {
    times.start(stage);
    bar.update(done, 1, stage);
  };
  AutorigResult result;
  times.start("weld and normals");
  try {
    result = autorig_with_report(hand.mesh, hand.skeleton, relative.empty() ? fs::absolute(mesh_file).string() : relative, rig_options);
  } catch (const InputError& e) {
    // What autorig refuses is where the skeleton sits in the mesh, or which joints it has.
    const std::string source = options.skeleton ? *options.skeleton : mesh_file + ": " + hand.skeleton_from;
    throw InputError(source + ": cannot rig " + mesh_file + ": " + e.what());
  }
  Rig& rig = result.rig;
  rig.mesh_name = options.mesh_name;
  rig.units = hand.info.units;
  rig.up_axis = hand.info.up_axis;
  rig.left = hand.left;
  check_rig_mesh(rig, hand.mesh, *out);
  times.start("rig check and save");
  save_rig(*out, rig);
  times.close();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (const RepairedLink& r : result.repair.added)
    std::printf("repair: added point %d (moved by %s) at vertex %d, cutting its link to %s\n", r.point_id,
                r.joint.empty() ? "none: the forearm" : r.joint.c_str(), r.vertex,
                r.cut_point < 0 ? "a cage corner" : ("point " + std::to_string(r.cut_point)).c_str());
  if (rig_options.repair_rounds > 0)
    std::printf("repair: %zu crossing links beyond the webs, %zu points added in %d rounds, %zu links left\n", result.repair.links_before,
                result.repair.added.size(), result.repair.rounds, result.repair.links_after);
  if (rig_options.repair_rounds > 0)
    std::printf("repair: links over a weight of %g: %zu before, %zu after; largest weight from points that do not follow the skin: %.4f before, %.4f after; %.2f s (%.2f s of processor time)\n",
                kHeavyLink, result.repair.heavy_before, result.repair.heavy_after, result.repair.worst_before, result.repair.worst_after,
                result.repair.seconds, result.repair.cpu_seconds);
  for (const CalibratedJoint& j : result.calibration)
    for (const CalibratedAngle& a : j.angles)
      std::printf("inflation: %s at %g degrees: bent segments' volume %+.2f%% with the default curve, %+.2f%% calibrated (weights' rise x%.3g)\n",
                  j.joint.c_str(), a.angle, 100 * a.before, 100 * a.after, a.factor);
  std::printf("stages: %s\n", times.text().c_str());
  std::size_t counts[3] = {0, 0, 0};
  for (const RigPoint& p : rig.points) ++counts[static_cast<int>(p.kind)];
  std::printf("rigged %zu vertices with %zu joints, %zu wrinkles, %zu control points (%zu standard, %zu constraint, %zu inflation) in %.1f s: wrote %s\n",
              hand.mesh.vertex_count(), rig.skeleton.size(), rig.wrinkles.size(), rig.points.size(), counts[0], counts[1],
              counts[2], seconds, out->c_str());
  return 0;
}

}  // namespace

const Command kAutorigCommand{"autorig", "handrig autorig MESH [--mesh NAME] [--skeleton S.json | --fit] [--joint-map M.json] --out RIG.json",
                              "rig a hand mesh automatically (wrinkles, control points)", run_autorig};

}  // namespace handrig::app
