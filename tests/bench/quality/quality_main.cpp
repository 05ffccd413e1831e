// handrig_quality: how DFFD (degree 1, degree 3, degree 3 with inflation) compares with linear blend
// skinning on the bundled hand, for a 90-degree PIP bend, a 90-degree MCP bend and a fist
// (README.md, "DFFD against linear blend skinning"). Prints a Markdown table.
//
//   handrig_quality [--rig RIG.json] [--pictures DIR] [--where]
//   (DIR/fist-<method>.png, 480x360, headless; --where: after the table, the vertex of the largest
//   crosstalk at degree 3 and the moved control points that reach it)
//
// A face counts as turned over at a crease when it lies within 0.1 hand lengths of a crease centre:
// a bent joint's centre or, for a digit's proximal joint, the crotch of a web beside that digit (the
// digital crease runs there). Crosstalk is measured over the other digits' skin beyond their webs'
// crotches, and separately over the webs.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "bench/quality/crosstalk_report.h"
#include "bench/quality/measures.h"
#include "dffd/error.h"
#include "mesh/mesh_queries.h"
#include "render/image.h"
#include "render/offscreen.h"
#include "rig/digit_gap_layers.h"
#include "rig/linear_blend_skinning.h"
#include "rig/posing.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "view/camera.h"

namespace handrig::quality {
namespace {

struct Pose {
  std::string name;
  PoseAngles angles;
  std::vector<std::string> bent;  ///< the joints it bends
  std::vector<std::string> pair;  ///< the bent segment pair whose volume is measured
  bool crosstalk = false;         ///< one finger alone: measure the others
};

std::vector<Pose> poses() {
  Pose fist{"fist", {}, {}, {"middle_mcp", "middle_pip"}, false};
  for (const char* f : {"index", "middle", "ring", "pinky"}) {
    const std::string s = f;
    fist.angles[s + "_mcp"]["flex"] = 80;
    fist.angles[s + "_pip"]["flex"] = 95;
    fist.angles[s + "_dip"]["flex"] = 60;
    for (const char* j : {"_mcp", "_pip", "_dip"}) fist.bent.push_back(s + j);
  }
  fist.angles["thumb_cmc"]["flex"] = 30;
  fist.angles["thumb_cmc"]["abduct"] = 20;
  fist.angles["thumb_mcp"]["flex"] = 45;
  fist.angles["thumb_ip"]["flex"] = 50;
  for (const char* j : {"thumb_cmc", "thumb_mcp", "thumb_ip"}) fist.bent.push_back(j);
  return {
      {"PIP 90", {{"middle_pip", {{"flex", 90}}}}, {"middle_pip"}, {"middle_mcp", "middle_pip"}, true},
      {"MCP 90", {{"middle_mcp", {{"flex", 90}}}}, {"middle_mcp"}, {"middle_cmc", "middle_mcp"}, true},
      fist,
  };
}

std::vector<int> joints_named(const Skeleton& s, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const std::string& n : names) out.push_back(*s.find(n));
  return out;
}

double mean_edge_length(const Mesh& mesh) {
  double sum = 0;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) sum += glm::distance(mesh.positions[t[k]], mesh.positions[t[(k + 1) % 3]]);
  return sum / (3.0 * static_cast<double>(mesh.face_count()));
}

/// "DFFD degree 3 + inflation" -> "dffd-degree-3-inflation".
std::string file_name(const std::string& method) {
  std::string out;
  for (const char c : method) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

/// The posed skin alone, three-quarter view, 480x360.
void save_picture(const Mesh& posed, const std::string& path) {
  render::Scene scene;
  scene.skin.positions = posed.positions;
  scene.skin.triangles = posed.triangles;
  const view::Camera camera = view::frame_box(view::bounds_of(posed.positions), view::NamedView::three_quarter, 480.0 / 360.0);
  render::write_png(render::render_offscreen(scene, camera, 480, 360), path);
}

int run(int argc, char** argv) {
  std::string rig_path = std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json";
  std::string pictures;
  bool where = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--rig") && i + 1 < argc) rig_path = argv[++i];
    if (!std::strcmp(argv[i], "--pictures") && i + 1 < argc) pictures = argv[++i];
    if (!std::strcmp(argv[i], "--where")) where = true;
  }
  const LoadedRig loaded = load_rig(rig_path);
  const Mesh& rest = loaded.mesh;
  const Skeleton& skeleton = loaded.rig.skeleton;
  const BoneLayout bones = bone_layout(rest.positions, skeleton);
  const double hand_length = glm::distance(skeleton.joint(*skeleton.find("wrist")).center, bones.tips[*skeleton.find("middle_dip")]);
  const SkinWeights lbs = distance_skin_weights(rest.positions, skeleton, bones);
  const std::vector<int> digit = vertex_digits(skeleton, bones);
  // The digits (vertex_digits numbers them by their first joint) and the palm (by the root).
  const int palm = skeleton.order().front(), thumb = *skeleton.find("thumb_cmc");
  const std::vector<int> fingers = joints_named(skeleton, {"index_cmc", "middle_cmc", "ring_cmc", "pinky_cmc"});
  std::vector<int> digits = fingers;
  digits.push_back(thumb);
  // The webs between the fingers, and the thumb's first web, whose skin is the palm's.
  std::vector<Crotch> crotches = web_crotches(rest, bones, skeleton, digit, fingers);
  for (const Crotch& c : web_crotches(rest, bones, skeleton, digit, {thumb, palm})) crotches.push_back(c);
  const auto digit_name = [&](int d) { return d == palm ? std::string("palm") : skeleton.joint(d).name.substr(0, skeleton.joint(d).name.find('_')); };
  // The other digits' skin when the middle finger bends, beyond their webs and in them.
  const DigitSkin others = digit_skin(rest, bones, skeleton, digit, crotches, digits, *skeleton.find("middle_cmc"), mean_edge_length(rest));

  Rig plain = loaded.rig;
  for (Wrinkle& w : plain.wrinkles) w.inflation_curve.clear();
  Rig linear = plain;
  linear.dffd.degree = 1;
  plain.dffd.degree = 3;
  Rig inflated = loaded.rig;
  inflated.dffd.degree = 3;
  const auto t0 = std::chrono::steady_clock::now();
  const RigDeformer d1(linear, rest.positions), d3(plain, rest.positions), d3i(inflated, rest.positions);
  const double freeze_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 3;

  struct Method {
    std::string name;
    std::function<std::vector<glm::dvec3>(const JointAngles&)> pose;
  };
  const std::vector<Method> methods{
      {"DFFD degree 1", [&](const JointAngles& a) { return d1.pose(a); }},
      {"DFFD degree 3", [&](const JointAngles& a) { return d3.pose(a); }},
      {"DFFD degree 3 + inflation", [&](const JointAngles& a) { return d3i.pose(a); }},
      {"LBS, distance weights", [&](const JointAngles& a) {
         std::vector<glm::dvec3> out(rest.vertex_count());
         linear_blend_skin(rest.positions, lbs, forward_kinematics(skeleton, a), out);
         return out;
       }},
  };

  std::printf("Bundled hand: %zu vertices, %zu triangles, %zu control points; hand length %.2f cm; freeze %.2f s.\n\n",
              rest.vertex_count(), rest.face_count(), loaded.rig.points.size(), hand_length, freeze_s);
  std::printf("Webs' crotches (crease centres for their digits' proximal joints, with the joints' centres):");
  for (const Crotch& c : crotches) {
    const glm::dvec3& x = rest.positions[c.vertex];
    std::printf(" %s-%s (%.2f, %.2f, %.2f);", digit_name(c.digit_a).c_str(), digit_name(c.digit_b).c_str(), x.x, x.y, x.z);
  }
  std::printf("\n\n");
  std::printf("| pose | method | non-finite | faces turned over | of them away from creases | segment-pair volume vs rest | self-intersecting pairs | crosstalk: other digits beyond their webs; in the webs |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  const int self_rest = static_cast<int>(self_intersecting_pairs(rest));
  std::vector<std::string> notes;
  for (const Pose& pose : poses()) {
    const JointAngles angles = resolve_pose(skeleton, pose.angles, pose.name).angles;
    const std::vector<Rigid> world = forward_kinematics(skeleton, angles);
    const std::vector<int> bent = joints_named(skeleton, pose.bent);
    const std::vector<int> pair = joints_named(skeleton, pose.pair);
    const double rest_volume = region_volume(rest, rest.positions, bones, pair);
    for (const Method& m : methods) {
      Mesh posed = rest;
      posed.positions = m.pose(angles);
      const int broken = non_finite_vertices(posed.positions);
      const Flips flips =
          turned_over_faces(rest, posed.positions, bones, world, crease_centres(rest, skeleton, crotches, bent), 0.1 * hand_length);
      const double volume = region_volume(rest, posed.positions, bones, pair) / rest_volume;
      const long self = broken ? -1 : static_cast<long>(self_intersecting_pairs(posed)) - self_rest;
      char crosstalk[128] = "—";
      if (pose.crosstalk) {
        const Displacement fingers_out = largest_displacement(rest.positions, posed.positions, others.beyond_webs);
        const Displacement webs = largest_displacement(rest.positions, posed.positions, others.webs);
        std::snprintf(crosstalk, sizeof crosstalk, "%.4f cm (%.3f%%); %.3f cm (%.2f%%)", fingers_out.distance,
                      100 * fingers_out.distance / hand_length, webs.distance, 100 * webs.distance / hand_length);
        if (where && &m == &methods[1]) {
          std::vector<int> all = others.beyond_webs;
          all.insert(all.end(), others.webs.begin(), others.webs.end());
          notes.push_back(pose.name + ", " + m.name + ": " + std::to_string(vertices_reached(d3, angles, all)) +
                          " vertices of the other digits reached by moved points; largest beyond their webs:");
          for (const std::string& n : crosstalk_report(d3, bones, angles, fingers_out.vertex, rest.positions)) notes.push_back(n);
          notes.push_back("largest in the webs:");
          for (const std::string& n : crosstalk_report(d3, bones, angles, webs.vertex, rest.positions)) notes.push_back(n);
        }
      }
      std::printf("| %s | %s | %d | %d (%.2f%%) | %d | %+.1f%% | %ld | %s |\n", pose.name.c_str(), m.name.c_str(), broken,
                  flips.count, 100.0 * flips.count / rest.face_count(), flips.away_from_creases, 100 * (volume - 1), self,
                  crosstalk);
      if (!pictures.empty() && pose.name == "fist") save_picture(posed, pictures + "/fist-" + file_name(m.name) + ".png");
    }
  }
  if (where) {
    std::size_t sum = 0, most = 0;
    for (std::size_t v = 0; v < rest.vertex_count(); ++v) {
      sum += d3.deformer().row(static_cast<int>(v)).size();
      most = std::max(most, d3.deformer().row(static_cast<int>(v)).size());
    }
    notes.push_back("natural neighbours per vertex: " + std::to_string(static_cast<double>(sum) / rest.vertex_count()) + " on average, " +
                    std::to_string(most) + " at most");
  }
  if (!notes.empty()) std::printf("\n");
  for (const std::string& n : notes) std::printf("%s\n", n.c_str());
  return 0;
}

}  // namespace
}  // namespace handrig::quality

int main(int argc, char** argv) {
  try {
    return handrig::quality::run(argc, argv);
  } catch (const handrig::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
