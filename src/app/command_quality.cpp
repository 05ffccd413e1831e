// `handrig quality RIG.json [--digit NAME] [--pose P.json ...] [--baseline file|distance|dqs ...]
// [--pictures DIR] [--json OUT] [--joint-map M.json]`: the rig's DFFD against the skinning a user
// runs today (src/quality): linear blend skinning with the mesh file's own weights when it has
// them, with distance weights, and dual-quaternion skinning with the same weights; a table on
// stdout naming the rig, JSON for scripts, heat maps of each method's worst pose.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "app/bundled_rig.h"
#include "app/command_line.h"
#include "app/commands.h"
#include "app/frozen_rig.h"
#include "dffd/error.h"
#include "exchange/file_skin_weights.h"
#include "exchange/joint_names.h"
#include "mesh/mesh_io.h"
#include "quality/crosstalk_report.h"
#include "quality/report_json.h"
#include "quality/report_table.h"
#include "quality/skinning.h"
#include "render/image.h"
#include "render/offscreen.h"
#include "rig/pose_file.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "view/camera.h"

namespace handrig::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
    "usage: handrig quality RIG.json [--digit NAME] [--pose P.json ...] [--baseline file|distance|dqs ...]\n"
    "                       [--pictures DIR] [--json OUT] [--joint-map M.json] [--where]\n";

constexpr const char* kHelp =
    "Measures the rig's DFFD against the skinning you would otherwise run, on the rig's skeleton:\n"
    "  file      linear blend skinning (LBS) with the mesh file's own skin weights (glTF, FBX)\n"
    "  distance  LBS with distance weights (the four nearest bones, 1/d^4)\n"
    "  dqs       dual-quaternion skinning with the same weights\n"
    "(default: all of them the mesh allows). Poses: a 90-degree flex of each PIP, MCP and DIP (the\n"
    "thumb's MCP and IP) of the digit NAME, or of every digit in turn (the worst is reported), the\n"
    "fist (assets/poses/fist.pose.json) when the skeleton has its joints, and each --pose file.\n"
    "Per pose and method: non-finite vertices; faces turned over against the rest normal turned by\n"
    "their bone (and of them, those farther than 0.1 hand lengths from a crease); volume of the bent\n"
    "segments and of the whole skin against rest; self-intersecting face pairs and vertices inside\n"
    "the skin (beyond the rest skin's); crosstalk: the largest move of another digit's skin beyond\n"
    "its webs, and in the webs; rigidity: the worst vertex of a segment the pose carries without\n"
    "bending it (beyond the next joint from a bent one), more than half its length from its joint,\n"
    "off that segment's rigid motion; seam copies pulled apart. Lengths in the rig's units and as a\n"
    "percentage of the hand's length (the root joint to the farthest bone tip).\n"
    "  --json OUT       the whole report as JSON (every pose, every method)\n"
    "  --pictures DIR   per method, its pose with the most faces turned over, as a heat map: where\n"
    "                   the skin should ride rigidly, blue (on its bone's motion) to red (0.5% of\n"
    "                   the hand's length or more off it); red also on faces turned over; plain\n"
    "                   grey where the skin is meant to bend\n"
    "  --joint-map M    the map from the file's joint names to the hand's (as for autorig)\n"
    "  --where          after the table, for each bend of one digit: the other digits' vertex the\n"
    "                   DFFD moved most and the moved control points among its natural neighbours\n";

std::string slug(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

/// The file's skin weights by the rig's joints, if the mesh file has them.
std::optional<quality::VertexWeights> file_weights(const LoadedRig& loaded, const std::optional<std::string>& joint_map) {
  const MeshFile file = read_mesh_file(loaded.mesh_file, {loaded.rig.mesh_name});
  if (file.info.skin_weights.empty()) return std::nullopt;
  const std::map<std::string, std::string> map = joint_map ? exchange::read_joint_map(*joint_map) : std::map<std::string, std::string>{};
  return quality::named_weights(exchange::file_skin_weights(file.info, map), loaded.rig.skeleton, loaded.mesh.vertex_count(),
                                loaded.mesh_file);
}

/// The fist from the bundled assets, if they are there and the skeleton has its joints.
std::optional<PoseAngles> fist_pose(const Skeleton& skeleton) {
  const std::optional<std::string> bundled = bundled_rig();
  if (!bundled) return std::nullopt;
  const fs::path path = fs::path(*bundled).parent_path() / "poses" / "fist.pose.json";
  if (!fs::exists(path)) return std::nullopt;
  try {
    return read_pose(path.string(), skeleton);
  } catch (const InputError&) {
    return std::nullopt;  // another skeleton than the hand's: no fist
  }
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(path + ": cannot write the file");
}

const CommandSyntax kSyntax{"quality",
                            kUsage,
                            kHelp,
                            {{"digit", true}, {"pose", true, true}, {"baseline", true, true}, {"pictures", true}, {"json", true},
                             {"joint-map", true}, {"where", false}},
                            {"RIG.json"}};

int run_quality(std::span<const std::string> args) {
  const std::optional<ParsedArgs> found = parse_command(args, kSyntax);
  if (!found) return 0;  // --help
  const ParsedArgs& parsed = *found;
  std::vector<std::string> baselines = parsed.values("baseline");
  for (const std::string& b : baselines)
    if (b != "file" && b != "distance" && b != "dqs") throw UsageError("--baseline " + b + ": expected file, distance or dqs", kUsage);
  const bool asked = !baselines.empty();
  if (!asked) baselines = {"file", "distance", "dqs"};
  const auto wants = [&](const char* b) { return std::find(baselines.begin(), baselines.end(), b) != baselines.end(); };

  const LoadedRig loaded = load_rig(parsed.positionals[0]);
  const Rig& rig = loaded.rig;
  const std::string name = fs::path(loaded.path).filename().string();
  const RigDeformer dffd = frozen_rig(loaded);
  quality::MeasuredHand hand;
  try {
    hand = quality::measured_hand(loaded.mesh, rig.skeleton);
  } catch (const InputError& e) {
    throw InputError(loaded.path + ": " + e.what());
  }

  quality::QualityReport report;
  report.rig = name;
  report.units = rig.units.empty() ? "cm" : rig.units;
  report.vertices = loaded.mesh.vertex_count();
  report.faces = loaded.mesh.face_count();
  report.control_points = rig.points.size();
  report.hand_length = hand.hand_length;

  // The methods: the rig's DFFD, then the baselines.
  std::vector<quality::Method> methods;
  const bool inflation = std::any_of(rig.wrinkles.begin(), rig.wrinkles.end(), [](const Wrinkle& w) { return w.inflation_point && !w.inflation_curve.empty(); });
  methods.push_back({"DFFD degree " + std::to_string(rig.dffd.degree) + (inflation ? " + inflation" : ""),
                     [&](const JointAngles& a) { return dffd.pose(a); }});
  const std::optional<quality::VertexWeights> from_file = wants("file") || wants("dqs") ? file_weights(loaded, parsed.value("joint-map")) : std::nullopt;
  if (asked && wants("file") && !from_file)
    throw InputError(loaded.path + ": --baseline file: the mesh " + loaded.mesh_file + " has no skin weights");
  if (!asked && !from_file) report.notes.push_back("the mesh " + loaded.mesh_file + " has no skin weights: no \"file\" baseline");
  const quality::VertexWeights by_distance = quality::distance_weights(loaded.mesh.positions, rig.skeleton, hand.bones);
  const auto lbs = [&](const quality::VertexWeights& w) {
    return [&, w](const JointAngles& a) { return quality::linear_blend(loaded.mesh.positions, w, forward_kinematics(rig.skeleton, a)); };
  };
  const auto dqs = [&](const quality::VertexWeights& w) {
    return [&, w](const JointAngles& a) { return quality::dual_quaternion_blend(loaded.mesh.positions, w, forward_kinematics(rig.skeleton, a)); };
  };
  if (wants("file") && from_file) methods.push_back({"LBS, the file's weights", lbs(*from_file)});
  if (wants("distance")) methods.push_back({"LBS, distance weights", lbs(by_distance)});
  if (wants("dqs") && from_file) methods.push_back({"DQS, the file's weights", dqs(*from_file)});
  if (wants("dqs") && (!from_file || !asked || wants("distance"))) methods.push_back({"DQS, distance weights", dqs(by_distance)});
  for (const quality::Method& m : methods) report.methods.push_back(m.name);

  // The poses.
  std::vector<quality::QualityPose> poses = quality::single_bends(rig.skeleton, parsed.value("digit"), loaded.path);
  if (!parsed.has("digit")) {
    if (const std::optional<PoseAngles> fist = fist_pose(rig.skeleton)) poses.push_back({"fist", "", *fist});
    else report.notes.push_back("no fist: the skeleton lacks the bundled fist's joints, or assets/poses is not found");
  }
  for (const std::string& p : parsed.values("pose")) poses.push_back({fs::path(p).filename().string(), "", read_pose(p, rig.skeleton)});
  if (poses.empty()) throw InputError(loaded.path + ": no joint to bend (no mcp, pip, dip or ip joint with a flex DOF) and no --pose given");

  report.poses = quality::measure_poses(hand, methods, poses, report.notes);
  std::cout << quality::report_table(report);
  for (const std::string& n : report.notes) std::cout << "note: " << n << "\n";
  if (const auto json = parsed.value("json")) write_text(*json, quality::report_json(report));
  if (parsed.has("where"))
    for (const quality::PoseResult& p : report.poses) {
      const quality::PoseMeasures& m = p.measures.front();
      if (!m.crosstalk_measured || m.crosstalk_vertex < 0) continue;
      std::cout << "\n" << (p.pose.digit.empty() ? p.pose.kind : p.pose.digit + " " + p.pose.kind) << ", " << methods.front().name << ":\n";
      for (const std::string& line : quality::crosstalk_report(dffd, hand.bones, p.angles, m.crosstalk_vertex, loaded.mesh.positions))
        std::cout << "  " << line << "\n";
    }

  if (const auto pictures = parsed.value("pictures")) {
    fs::create_directories(*pictures);
    std::optional<render::OffscreenRenderer> renderer;
    try {
      renderer.emplace();
    } catch (const render::GlError& e) {
      throw InputError("quality: " + std::string(e.what()));
    }
    for (std::size_t m = 0; m < methods.size(); ++m) {
      // Its worst pose: the most faces turned over, then the largest rigidity error.
      std::size_t worst = 0;
      const auto score = [&](std::size_t p) {
        const quality::PoseMeasures& x = report.poses[p].measures[m];
        return std::make_pair(x.turned_over, x.rigidity.distance + x.crosstalk_beyond_webs);
      };
      for (std::size_t p = 1; p < report.poses.size(); ++p)
        if (score(p) > score(worst)) worst = p;
      const quality::PoseResult& p = report.poses[worst];
      const std::vector<glm::dvec3> posed = methods[m].pose(p.angles);
      const std::vector<Rigid> world = forward_kinematics(rig.skeleton, p.angles);
      render::Scene scene;
      scene.skin.positions = posed;
      scene.skin.triangles = loaded.mesh.triangles;
      scene.skin.heat = quality::error_heat(hand, p.angles, world, posed, p.measures[m], 0.005 * hand.hand_length);
      scene.display.heat = true;
      const view::Camera camera = view::frame_box(view::bounds_of(posed), view::NamedView::three_quarter, 480.0 / 360.0);
      const std::string pose_name = p.pose.digit.empty() ? p.pose.kind : p.pose.digit + " " + p.pose.kind;
      const std::string path = (fs::path(*pictures) / (slug(methods[m].name) + "-" + slug(pose_name) + ".png")).string();
      render::write_png(renderer->render(scene, camera, 480, 360), path);
      std::cout << "picture: " << path << " (" << methods[m].name << ", " << pose_name << ")\n";
    }
  }
  return 0;
}

}  // namespace

const Command kQualityCommand{"quality",
                              "handrig quality RIG.json [--digit NAME] [--pose P.json ...] [--baseline file|distance|dqs] [--pictures DIR] [--json OUT]",
                              "the rig's DFFD against LBS (the file's weights, distance weights) and DQS, measured", run_quality};

}  // namespace handrig::app
