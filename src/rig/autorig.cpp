#include "rig/autorig.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <unordered_set>

#include "dffd/box3.h"
#include "dffd/error.h"
#include "mesh/mesh_queries.h"
#include "mesh/normals.h"
#include "mesh/vertex_weld.h"
#include "rig/bone_layout.h"
#include "rig/bone_feature_size.h"
#include "rig/digit_gap_layers.h"
#include "rig/digit_tip_caps.h"
#include "rig/knuckle_points.h"
#include "rig/spacing_grid.h"

namespace handrig {
namespace {

/// Builds the rig piece by piece; one per autorig() call.
class Builder {
 public:
  Builder(const Mesh& mesh, const Skeleton& skeleton, const AutorigOptions& options)
      : mesh_(mesh),
        skeleton_(skeleton),
        options_(options),
        normals_(vertex_normals(mesh.positions, mesh.triangles)),
        bones_((progress(0, "bones"), bone_layout(mesh.positions, skeleton, options.tips))) {
    children_.resize(skeleton.size());
    for (int j = 0; j < static_cast<int>(skeleton.size()); ++j)
      if (skeleton.joint(j).parent >= 0) children_[skeleton.joint(j).parent].push_back(j);
    for (const glm::dvec3& t : bones_.tips) length_ = std::max(length_, glm::distance(t, skeleton.joint(root()).center));
    spacing_ = options.spacing * length_;
    offset_ = options.offset * length_;
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) mean_edge_ += glm::distance(mesh.positions[t[k]], mesh.positions[t[(k + 1) % 3]]);
    if (!mesh.triangles.empty()) mean_edge_ /= 3.0 * static_cast<double>(mesh.triangles.size());
    // Palm vertices nearly as near to a neighbouring metacarpal turn with both.
    shared_with_.assign(mesh.vertex_count(), -1);
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
      const int a = bones_.owner[v], b = bones_.runner_up[v];
      if (a >= 0 && b >= 0 && bones_.runner_up_distance[v] < 1.15 * bones_.owner_distance[v] &&
          skeleton.joint(a).name.ends_with("_cmc") && skeleton.joint(b).name.ends_with("_cmc"))
        shared_with_[v] = b;
    }
    digit_ = vertex_digits(skeleton, bones_);
    features_ = bone_feature_sizes(mesh, bones_, spacing_);
    progress(0.05, "gaps between digits");
    gaps_ = digit_gaps(mesh.positions, digit_, std::max(2 * spacing_, options.gap_layer_reach * length_));
    // Where the other digit lies along the skin (a web's crotch) rather than across air, there is no
    // gap to keep apart, and dense points pinned to the skin there only shear it when both bend.
    air_gaps_ = gaps_.gap;
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
      if (const int a = gaps_.across[v]; a >= 0 && glm::dot(normals_[v], glm::normalize(mesh.positions[a] - mesh.positions[v])) <= options.gap_layer_facing)
        air_gaps_[v] = 2 * spacing_;
  }

  AutorigResult build(const std::string& mesh_path);

 private:
  void progress(double done, const std::string& stage) const {
    if (options_.progress) options_.progress(done, stage);
  }
  int root() const { return skeleton_.order().front(); }
  int joint(const std::string& name) const {
    const std::optional<int> j = skeleton_.find(name);
    if (!j) throw InputError("autorig: the skeleton has no joint \"" + name + "\" (it needs the default hand's joints)");
    return *j;
  }
  glm::dvec3 bone_out(int j) const { return bone_direction(skeleton_, bones_, j); }
  glm::dvec3 bone_in(int j) const {
    const int p = skeleton_.joint(j).parent;
    return p < 0 ? bone_out(j) : glm::normalize(skeleton_.joint(j).center - skeleton_.joint(p).center);
  }
  /// The spacing and offset of the points spawned over joint j's skin (-1: the forearm): the
  /// options' fractions of the hand's length, or, where the mesh resolves the skin coarsely
  /// (AutorigOptions::coarse_edge), of the skin's distance from the bone where that is smaller.
  bool coarse(int j) const { return j >= 0 && features_[j].edge >= options_.coarse_edge * features_[j].radius; }
  double local_spacing_of(int j) const { return coarse(j) ? std::min(spacing_, options_.radius_spacing * features_[j].radius) : spacing_; }
  double local_offset_of(int j) const { return coarse(j) ? std::min(offset_, options_.radius_offset * features_[j].radius) : offset_; }
  double bone_length(int j) const { return glm::distance(bones_.tips[j], skeleton_.joint(j).center); }
  /// The skin's inside test, built once for the gap layers and the inflation points.
  const MeshInsideTest& inside() {
    if (!inside_) inside_ = std::make_unique<MeshInsideTest>(mesh_);
    return *inside_;
  }

  void add_inflation_points(std::vector<Wrinkle>& wrinkles);
  void add_knuckle_points();
  void insert_knuckle_wrinkles(std::vector<Wrinkle>& wrinkles) const;
  int add_point(RigPoint p);
  int spawn_on_triangle(int t, double offset);
  void add_gap_layers(std::vector<Wrinkle>& wrinkles);
  void add_tip_caps(std::vector<Wrinkle>& wrinkles);
  std::vector<int> wrinkle_line(int j, bool closed, bool standard_on_back);
  std::vector<int> spawn_over(const std::vector<int>& owners);

  const Mesh& mesh_;
  const Skeleton& skeleton_;
  AutorigOptions options_;
  std::vector<glm::dvec3> normals_;
  BoneLayout bones_;
  std::vector<std::vector<int>> children_;
  std::vector<int> shared_with_;  ///< per vertex: a second metacarpal it turns with, or -1
  std::vector<int> digit_;        ///< per vertex: its digit (vertex_digits), or -1
  std::vector<BoneFeatureSize> features_;  ///< per joint: the skin's distance from its bone, the edges' length there
  DigitGaps gaps_;                ///< per vertex: distance to the skin of another digit (capped), and its vertex
  std::vector<double> air_gaps_;  ///< per vertex: that distance where the skin faces the other digit, else 2 spacings
  double length_ = 0, spacing_ = 0, offset_ = 0;
  double mean_edge_ = 0;  ///< mean length of the mesh's edges (each counted once per triangle side)
  std::vector<RigPoint> points_;
  std::unordered_set<int> bound_vertices_;
  std::vector<bool> no_spawn_;
  std::unique_ptr<MeshInsideTest> inside_;
  std::vector<std::pair<int, int>> knuckles_;  ///< (joint, point id) of each knuckle point
};

int Builder::add_point(RigPoint p) {
  p.id = static_cast<int>(points_.size());
  points_.push_back(p);
  return p.id;
}

int Builder::spawn_on_triangle(int t, double offset) {
  const auto& tri = mesh_.triangles[t];
  const glm::dvec3 a = mesh_.positions[tri[0]], b = mesh_.positions[tri[1]], c = mesh_.positions[tri[2]];
  const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  return add_point({0, PointKind::Standard, (a + b + c) * (1.0 / 3.0) + n * offset, 1.0, {}, t, offset});
}

std::vector<int> Builder::wrinkle_line(int j, bool closed, bool standard_on_back) {
  const Joint& joint = skeleton_.joint(j);
  const glm::dvec3 n = glm::normalize(bone_in(j) + bone_out(j));
  glm::dvec3 e1 = joint.dofs[0].axis - n * glm::dot(joint.dofs[0].axis, n);
  e1 = glm::normalize(e1);
  const glm::dvec3 e2 = glm::cross(n, e1);
  const int parent = joint.parent;
  // Around a finger's PIP and DIP on coarse skin more sectors, so that the line binds the ring of
  // vertices about the joint instead of leaving some to blend the two segments' points across a
  // single triangle (the fist folds them over).
  const bool finger_ring = closed && parent >= 0 && !joint.name.starts_with("thumb");
  const bool finger_mcp = !closed && parent >= 0 && joint.name.ends_with("_mcp") && !joint.name.starts_with("thumb");
  const int sectors = !coarse(j)   ? options_.line_points
                      : finger_ring ? std::max(options_.line_points, options_.coarse_line_points)
                      : finger_mcp  ? options_.line_points
                                    : std::max(options_.line_points, options_.coarse_other_line_points);
  std::vector<int> best(sectors, -1);
  std::vector<double> best_distance(sectors, INFINITY);
  // A quarter spacing either side of the joint's plane, or, on a coarse mesh whose edges are longer,
  // most of an edge, so that the band always holds a ring of vertices.
  const double band = std::max(0.25 * spacing_, 0.75 * mean_edge_);
  for (std::size_t v = 0; v < mesh_.vertex_count(); ++v) {
    const int o = bones_.owner[v];
    if (o != j && (o != parent || parent < 0) && !(parent < 0 && o == -1)) continue;
    const glm::dvec3 r = mesh_.positions[v] - joint.center;
    const double h = std::abs(glm::dot(r, n));
    if (h > band || bound_vertices_.count(static_cast<int>(v))) continue;
    double angle = std::atan2(glm::dot(r, e2), glm::dot(r, e1));
    if (!std::isfinite(angle)) continue;
    if (angle < 0) angle += 2 * std::numbers::pi;
    const int s = std::min(sectors - 1, static_cast<int>(angle / (2 * std::numbers::pi) * sectors));
    if (h < best_distance[s]) best_distance[s] = h, best[s] = static_cast<int>(v);
  }
  // Open lines start after their widest gap, so the points run in one piece.
  int start = 0;
  if (!closed) {
    int gap = 0;
    for (int s = 0; s < sectors; ++s) {
      if (best[s] >= 0) continue;
      int run = 0;
      while (run < sectors && best[(s + run) % sectors] < 0) ++run;
      if (run > gap) gap = run, start = (s + run) % sectors;
    }
  }
  std::vector<int> ids;
  const glm::dvec3 back = -glm::cross(skeleton_.joint(root()).dofs[0].axis, bone_out(root()));  // away from the palm
  for (int k = 0; k < sectors; ++k) {
    const int v = best[(start + k) % sectors];
    if (v < 0) continue;
    if (standard_on_back && glm::dot(normals_[v], back) > 0.3) {
      ids.push_back(add_point({0, PointKind::Standard, mesh_.positions[v] + normals_[v] * offset_, 1.0, {}, {}, {}}));
    } else {
      bound_vertices_.insert(v);
      ids.push_back(add_point({0, PointKind::Constraint, mesh_.positions[v], 1.0, v, {}, {}}));
    }
  }
  const int needed = closed ? 3 : 2;
  if (static_cast<int>(ids.size()) < needed)
    throw InputError("autorig: found no skin around joint " + joint.name + ": does the skeleton sit in the mesh?");
  return ids;
}

/// Standard points spawned over the triangles whose three vertices belong to one of `owners`
/// at least `spacing_` apart from each other and from the points so far, in triangle order.
std::vector<int> Builder::spawn_over(const std::vector<int>& owners) {
  std::vector<int> ids;
  const auto owned = [&](int v) { return std::find(owners.begin(), owners.end(), bones_.owner[v]) != owners.end(); };
  SpacingGrid taken(spacing_);
  for (const RigPoint& p : points_) taken.add(p.position);
  SpacingGrid outer(2 * spacing_);
  for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
    const auto& tri = mesh_.triangles[t];
    const bool mine = owned(tri[0]) && owned(tri[1]) && owned(tri[2]);
    if (!mine || no_spawn_[t]) continue;
    const glm::dvec3 centre = (mesh_.positions[tri[0]] + mesh_.positions[tri[1]] + mesh_.positions[tri[2]]) * (1.0 / 3.0);
    // Between digits the points come closer together and nearer the skin, so that each digit's
    // points, not its neighbour's, are the natural neighbours of its skin.
    const double local_spacing = local_spacing_of(bones_.owner[tri[0]]), local_offset = local_offset_of(bones_.owner[tri[0]]);
    const double gap = std::min({air_gaps_[tri[0]], air_gaps_[tri[1]], air_gaps_[tri[2]], 2 * local_spacing});
    const double spacing = std::clamp(0.9 * gap, 0.35 * local_spacing, local_spacing);
    if (taken.any_within(centre, spacing)) continue;
    ids.push_back(spawn_on_triangle(static_cast<int>(t), std::min(local_offset, 0.3 * gap)));
    taken.add(points_.back().position);
    // Where the next digit is far (the fingertips, the outer sides), a second point further out
    // closes this skin's Voronoi cells, which would otherwise reach across to the next digit.
    if (gap > local_spacing && !outer.any_within(centre, 2 * local_spacing)) {
      ids.push_back(spawn_on_triangle(static_cast<int>(t), 0.4 * gap));
      outer.add(centre);
    }
  }
  return ids;
}

void Builder::add_gap_layers(std::vector<Wrinkle>& wrinkles) {
  if (options_.gap_layer_reach <= 0) return;
  const GapLayerOptions layer{options_.gap_layer_fraction, options_.gap_layer_spacing, options_.gap_layer_reach * length_,
                              options_.gap_layer_min_gap * length_, options_.gap_layer_facing};
  for (const GapLayerPoint& g : digit_gap_layers(mesh_, normals_, bones_, digit_, gaps_, layer, &inside())) {
    const std::string& name = skeleton_.joint(g.joint).name;
    const auto w = std::find_if(wrinkles.begin(), wrinkles.end(), [&](const Wrinkle& w) { return w.joint == name; });
    if (w == wrinkles.end()) continue;
    w->influenced_points.push_back(add_point({0, PointKind::Standard, g.position, 1.0, {}, {}, {}}));
  }
}

/// A cap of points beyond each digit's tip (digit_tip_caps.h), moved with the tip's segment.
void Builder::add_tip_caps(std::vector<Wrinkle>& wrinkles) {
  if (!options_.tip_caps) return;
  SpacingGrid taken(spacing_);
  for (const RigPoint& p : points_) taken.add(p.position);
  std::vector<double> radii;
  for (const BoneFeatureSize& f : features_) radii.push_back(f.radius);
  for (const TipCapPoint& c : digit_tip_caps(mesh_, skeleton_, bones_, radii, offset_, spacing_)) {
    const std::string& name = skeleton_.joint(c.joint).name;
    const auto w = std::find_if(wrinkles.begin(), wrinkles.end(), [&](const Wrinkle& w) { return w.joint == name; });
    if (w == wrinkles.end() || taken.any_within(c.position, 0.5 * spacing_)) continue;
    w->influenced_points.push_back(add_point({0, PointKind::Standard, c.position, 1.0, {}, {}, {}}));
    taken.add(c.position);
  }
}

/// An inflation point over the flexor side of each finger and thumb segment, 0.4 along its bone.
void Builder::add_inflation_points(std::vector<Wrinkle>& wrinkles) {
  const int wrist = joint("wrist");
  const MeshInsideTest& inside = this->inside();
  for (Wrinkle& w : wrinkles) {
    const int j = joint(w.joint);
    if (w.name.ends_with("_cmc") || j == wrist || w.name == "thumb_cmc") continue;
    const Joint& jj = skeleton_.joint(j);
    const glm::dvec3 d = bone_out(j);
    const glm::dvec3 flexor = glm::normalize(glm::cross(jj.dofs[0].axis, d));
    const glm::dvec3 base = jj.center + d * (0.4 * bone_length(j));
    double reach = 0;
    for (std::size_t v = 0; v < mesh_.vertex_count(); ++v) {
      if (bones_.owner[v] != j) continue;
      const glm::dvec3 r = mesh_.positions[v] - base;
      const double along = glm::dot(r, flexor);
      if (along > reach && glm::length(r - flexor * along) < 0.25 * bone_length(j)) reach = along;
    }
    glm::dvec3 p = base + flexor * (reach + 2 * offset_);
    while (inside.contains(p)) p += flexor * offset_;
    w.inflation_point = add_point({0, PointKind::Inflation, p, 1.0, {}, {}, {}});
    w.inflation_curve = options_.inflation_curve;
    // No spawned points over the skin under it, so that it is that skin's natural neighbour and its
    // weight pulls the skin out.
    // In the segment's own spacing: on coarse skin, where the points come closer, a clearance of the
    // hand's spacing would leave the skin nearer the creases with no points of its own, and the
    // inflation point's pull there folds the crease in a fist.
    const double clear = (coarse(j) ? options_.coarse_inflation_clearance : options_.inflation_clearance) * local_spacing_of(j);
    const glm::dvec3 foot = base + flexor * reach;
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t)
      for (const int k : mesh_.triangles[t])
        if (glm::distance(mesh_.positions[k], foot) < clear) no_spawn_[t] = true;
  }
}

/// A knuckle point (knuckle_points.h) for each MCP, with no spawned points over the skin within
/// `knuckle_clearance` of the segment's spacing from its foot (so that the knuckle's skin has it for
/// a natural neighbour), in a wrinkle of its own (`knuckles_`, listed before the MCP's by
/// insert_knuckle_wrinkles): on its line (half the angle), its inflation point.
void Builder::add_knuckle_points() {
  if (options_.knuckle_reach <= 0) return;
  for (const KnucklePoint& k : knuckle_points(mesh_.positions, skeleton_, bones_, options_.knuckle_reach)) {
    const int id = add_point({0, PointKind::Inflation, k.position, 1.0, {}, {}, {}});
    knuckles_.emplace_back(k.joint, id);
    const double clear = options_.knuckle_clearance * local_spacing_of(k.joint);
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t)
      for (const int v : mesh_.triangles[t])
        if (glm::distance(mesh_.positions[v], k.foot) < clear) no_spawn_[t] = true;
  }
}

/// Each knuckle point's wrinkle before its MCP's, its axis the MCP's: fitting the skeleton to the
/// wrinkles (skeleton_fit.h) then ends with the MCP's own line, as without it.
void Builder::insert_knuckle_wrinkles(std::vector<Wrinkle>& wrinkles) const {
  for (const auto& [j, id] : knuckles_) {
    const std::string& name = skeleton_.joint(j).name;
    const auto at = std::find_if(wrinkles.begin(), wrinkles.end(), [&](const Wrinkle& w) { return w.joint == name; });
    if (at == wrinkles.end()) continue;
    Wrinkle w;
    w.name = name + "_knuckle";
    w.joint = name;
    w.wrinkle_points = {id};
    w.axis_from = at->name;
    w.inflation_point = id;
    w.inflation_curve = options_.knuckle_curve;
    wrinkles.insert(at, std::move(w));
  }
}

AutorigResult Builder::build(const std::string& mesh_path) {
  progress(0.15, "wrinkle lines");
  no_spawn_.assign(mesh_.triangles.size(), false);
  Rig rig;
  rig.mesh_path = mesh_path;
  rig.skeleton = skeleton_;
  const std::vector<std::string> fingers{"index", "middle", "ring", "pinky"};

  std::vector<Wrinkle> wrinkles;
  const auto line_wrinkle = [&](const std::string& name, bool closed, bool standard_on_back) {
    const int j = joint(name);
    Wrinkle w;
    w.name = name;
    w.joint = name;
    w.wrinkle_points = wrinkle_line(j, closed, standard_on_back);
    w.closed = closed;
    const glm::dvec3 axis = skeleton_.joint(j).dofs[0].axis;
    const auto [lo, hi] = std::minmax_element(w.wrinkle_points.begin(), w.wrinkle_points.end(), [&](int a, int b) {
      return glm::dot(points_[a].position, axis) < glm::dot(points_[b].position, axis);
    });
    w.axis_points = std::pair{*lo, *hi};
    return w;
  };

  // Lines first (they take their vertices), then the points over each segment.
  wrinkles.push_back(line_wrinkle("wrist", true, false));
  wrinkles.push_back(line_wrinkle("thumb_cmc", false, true));
  wrinkles.push_back(line_wrinkle("thumb_mcp", true, false));
  wrinkles.push_back(line_wrinkle("thumb_ip", true, false));
  for (const std::string& f : fingers) {
    wrinkles.push_back(line_wrinkle(f + "_mcp", false, false));
    wrinkles.push_back(line_wrinkle(f + "_pip", true, false));
    wrinkles.push_back(line_wrinkle(f + "_dip", true, false));
  }
  for (const std::string& f : fingers) {
    Wrinkle w;
    w.name = f + "_cmc";
    w.joint = f + "_cmc";
    w.axis_from = "wrist";
    wrinkles.push_back(w);
  }
  progress(0.25, "gap layers");
  add_gap_layers(wrinkles);  // first: the spawned points keep clear of the layers
  add_tip_caps(wrinkles);
  progress(0.4, "inflation points");
  add_inflation_points(wrinkles);  // before the spawned points, which keep clear of their skin
  add_knuckle_points();  // the same
  inside_.reset();  // its tree over every triangle is not needed past here: not held through the repair
  progress(0.45, "spawned points");
  spawn_over({-1});  // the forearm stump: in no wrinkle, it anchors the skin below the wrist
  for (Wrinkle& w : wrinkles) {
    progress(0.45 + 0.2 * static_cast<double>(&w - wrinkles.data()) / static_cast<double>(wrinkles.size()), "spawned points");
    const std::vector<int> spawned = spawn_over({joint(w.joint)});
    w.influenced_points.insert(w.influenced_points.end(), spawned.begin(), spawned.end());
  }
  // Palm points between two metacarpals turn with both.
  for (Wrinkle& w : wrinkles) {
    const int j = joint(w.joint);
    if (!w.name.ends_with("_cmc")) continue;
    for (Wrinkle& other : wrinkles) {
      if (&other == &w || !other.name.ends_with("_cmc")) continue;
      for (const int id : other.influenced_points) {
        const auto& tri = mesh_.triangles[*points_[id].triangle];
        if (shared_with_[tri[0]] == j || shared_with_[tri[1]] == j || shared_with_[tri[2]] == j)
          if (std::find(w.influenced_points.begin(), w.influenced_points.end(), id) == w.influenced_points.end())
            w.influenced_points.push_back(id);
      }
    }
  }
  insert_knuckle_wrinkles(wrinkles);
  rig.points = points_;
  rig.wrinkles = std::move(wrinkles);
  AutorigResult out{std::move(rig), {}};
  if (options_.repair_rounds > 0) {
    progress(0.65, "repair pass");
    out.repair = repair_crossing_links(out.rig, mesh_.positions, bones_, options_.repair_step * length_, options_.repair_rounds);
  }
  if (options_.calibrate_inflation) {
    progress(0.9, "inflation calibration");
    out.calibration = calibrate_inflation(out.rig, mesh_, bones_, options_.calibration);
  }
  progress(1.0, "done");
  return out;
}

const std::vector<std::string>& needed_joints() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out{"wrist", "thumb_cmc", "thumb_mcp", "thumb_ip"};
    for (const char* f : {"index", "middle", "ring", "pinky"})
      for (const char* j : {"_cmc", "_mcp", "_pip", "_dip"}) out.push_back(std::string(f) + j);
    return out;
  }();
  return names;
}

/// `skeleton` with its joints in one order whatever the file's: the default hand's names first, in
/// the default skeleton's order, then any others by name; parents renumbered.
Skeleton canonical_order(const Skeleton& skeleton) {
  static const std::vector<std::string> kOrder{
      "wrist",      "index_cmc",  "index_mcp", "index_pip", "index_dip",  "middle_cmc", "middle_mcp",
      "middle_pip", "middle_dip", "ring_cmc",  "ring_mcp",  "ring_pip",   "ring_dip",   "pinky_cmc",
      "pinky_mcp",  "pinky_pip",  "pinky_dip", "thumb_cmc", "thumb_mcp",  "thumb_ip"};
  const auto rank = [&](const std::string& name) {
    const auto it = std::find(kOrder.begin(), kOrder.end(), name);
    return static_cast<int>(it - kOrder.begin());
  };
  std::vector<int> order(skeleton.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = static_cast<int>(j);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const std::string &na = skeleton.joint(a).name, &nb = skeleton.joint(b).name;
    return std::pair(rank(na), na) < std::pair(rank(nb), nb);
  });
  std::vector<int> new_index(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) new_index[order[i]] = static_cast<int>(i);
  std::vector<Joint> joints;
  for (const int j : order) {
    Joint joint = skeleton.joint(j);
    if (joint.parent >= 0) joint.parent = new_index[joint.parent];
    joints.push_back(std::move(joint));
  }
  return Skeleton(std::move(joints));
}

}  // namespace

void check_skeleton_for_autorig(const Mesh& mesh, const Skeleton& skeleton) {
  std::string missing;
  for (const std::string& name : needed_joints())
    if (!skeleton.find(name)) missing += (missing.empty() ? "" : ", ") + name;
  if (!missing.empty()) throw InputError("autorig: the skeleton has no joint " + missing + " (the auto-rig needs the default hand's joints)");
  if (mesh.positions.empty()) throw InputError("autorig: the mesh has no vertices");
  Box3 box;
  for (const glm::dvec3& p : mesh.positions) box.extend(p);
  const double reach = box.diagonal();
  for (const Joint& j : skeleton.joints()) {
    const glm::dvec3 nearest{std::clamp(j.center.x, box.lo.x, box.hi.x), std::clamp(j.center.y, box.lo.y, box.hi.y),
                       std::clamp(j.center.z, box.lo.z, box.hi.z)};
    if (!(glm::distance(nearest, j.center) <= reach))
      throw InputError("autorig: joint " + j.name + " is centred far outside the mesh, " + std::to_string(glm::distance(nearest, j.center)) +
                       " from its box (whose diagonal is " + std::to_string(reach) + "): the skeleton does not sit in the mesh");
  }
}

AutorigResult autorig_with_report(const Mesh& mesh, const Skeleton& skeleton, const std::string& mesh_path, const AutorigOptions& options) {
  check_skeleton_for_autorig(mesh, skeleton);
  const Skeleton ordered = canonical_order(skeleton);
  const VertexWeld weld = weld_equal_positions(mesh.positions);
  if (weld.identity()) return Builder(mesh, ordered, options).build(mesh_path);
  // Seams split by the file's uvs or normals: rigged on the welded skin, constraint points bound to
  // each place's first copy in the file.
  AutorigResult out = Builder(welded_mesh(mesh, weld), ordered, options).build(mesh_path);
  for (RigPoint& p : out.rig.points)
    if (p.vertex) p.vertex = weld.first[*p.vertex];
  for (RepairedLink& r : out.repair.added) r.vertex = weld.first[r.vertex];
  return out;
}

Rig autorig(const Mesh& mesh, const Skeleton& skeleton, const std::string& mesh_path, const AutorigOptions& options) {
  return autorig_with_report(mesh, skeleton, mesh_path, options).rig;
}

}  // namespace handrig
