#include "bench/bench_scene.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "mesh/primitives.h"

namespace handrig::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 0.1;
constexpr double kLength = 0.8;
constexpr double kCreases[3] = {0.2, 0.48, 0.66};
constexpr double kBoneEnds[5] = {-kRadius, kCreases[0], kCreases[1], kCreases[2], kLength + kRadius};
constexpr double kFlexDegrees[3] = {30, 50, 35};
const glm::dvec3 kFlexAxis{-1, 0, 0};  // positive flex curls the tip towards -Z, the palm

constexpr std::size_t kControls = 1000;
constexpr int kCreaseLine = 48;         // constraint points on each crease line
constexpr int kCreaseSide = 32;         // constraint points on each ring beside a crease line
constexpr double kCreaseSideGap = 0.3;  // of the radius, between a crease line and its side rings
constexpr int kInsidePerBone = 2;
constexpr int kConstraintEvery = 5;  // of the scattered surface points; the others make the shell
constexpr double kShellOffset = 0.03;  // of the radius, along the normal
constexpr double kProbeOffset = 0.015;

double bump(double t) { return std::exp(-t * t); }

/// Radial scale of the tube at height y towards unit direction `dir` from the axis: thinner towards
/// the tip, knuckles on the back (+Z) at the creases, folds on the palm side (-Z) at the creases,
/// pads on the palm side in the middle of each phalanx.
double radial_scale(double y, const glm::dvec3& dir) {
  const double back = std::pow(std::max(0.0, dir.z), 2), palm = std::pow(std::max(0.0, -dir.z), 2);
  double bulge = 0;
  for (double c : kCreases)
    bulge += 0.10 * back * bump((y - c) / (0.6 * kRadius)) - 0.05 * palm * bump((y - c) / (0.25 * kRadius));
  const double pads[3] = {(kCreases[0] + kCreases[1]) / 2, (kCreases[1] + kCreases[2]) / 2, (kCreases[2] + kLength) / 2};
  for (double m : pads) bulge += 0.08 * palm * bump((y - m) / kRadius);
  return (1.0 - 0.15 * std::clamp(y / kLength, 0.0, 1.0)) * (1.0 + bulge);
}

/// A capsule along +Y of about `vertices` vertices with roughly square quads.
Mesh plain_capsule(std::size_t vertices) {
  const double meridian = kLength + kPi * kRadius;
  const int segments = std::max(12, static_cast<int>(std::lround(std::sqrt(vertices * 2 * kPi * kRadius / meridian))));
  const int circles = std::max(5, static_cast<int>((vertices - 2) / segments));
  const int per_cap = std::max(2, static_cast<int>(std::lround(circles * (kPi * kRadius / 2) / meridian)));
  return make_capsule(kRadius, kLength, per_cap, std::max(1, circles - 2 * per_cap + 1), segments);
}

/// The point of the plain capsule at height y in [-r, L + r] and angle (from +X towards +Z).
glm::dvec3 capsule_point(double y, double angle) {
  const double h = y < 0 ? -y : std::max(0.0, y - kLength);
  const double rho = std::sqrt(std::max(0.0, kRadius * kRadius - h * h));
  return {rho * std::cos(angle), y, rho * std::sin(angle)};
}

std::vector<glm::dvec3> vertex_normals(const Mesh& mesh) {
  std::vector<glm::dvec3> n(mesh.vertex_count());
  for (const auto& t : mesh.triangles) {
    const glm::dvec3& p = mesh.positions[t[0]];
    const glm::dvec3 f = glm::cross(mesh.positions[t[1]] - p, mesh.positions[t[2]] - p);
    for (int v : t) n[v] += f;
  }
  for (glm::dvec3& v : n) v = glm::normalize(v);
  return n;
}

/// Index of the vertex nearest to each target (brute force, once per scene).
std::vector<int> nearest_vertices(const std::vector<glm::dvec3>& vertices, const std::vector<glm::dvec3>& targets) {
  std::vector<int> out(targets.size());
  tbb::parallel_for(std::size_t(0), targets.size(), [&](std::size_t i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < vertices.size(); ++v) {
      const glm::dvec3 d = vertices[v] - targets[i];
      const double d2 = glm::dot(d, d);
      if (d2 < best) best = d2, out[i] = static_cast<int>(v);
    }
  });
  return out;
}

/// Rotation by `degrees` about the line through `centre` along unit `axis` (right-hand rule).
Affine rotation_about(const glm::dvec3& centre, const glm::dvec3& axis, double degrees) {
  const double a = degrees * kPi / 180, c = std::cos(a), s = std::sin(a), t = 1 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  // glm::dmat3 takes its entries column by column: the transpose of the rows written here.
  const glm::dmat3 r = glm::transpose(glm::dmat3(t * x * x + c, t * x * y - s * z, t * x * z + s * y, t * x * y + s * z,
                                                 t * y * y + c, t * y * z - s * x, t * x * z - s * y, t * y * z + s * x,
                                                 t * z * z + c));
  return {r, centre - r * centre};
}

int bone_at(double y) {
  int b = 0;
  for (double c : kCreases) b += y > c;
  return b;
}

/// Where a site of the rig comes from, and how it moves in the posed frame.
struct Site {
  enum Role { CreaseLine, Surface, Shell, Inside } role;
  glm::dvec3 target;  // on the plain capsule (surface roles) or the rest position (inside)
  int crease = -1;
};

std::vector<Site> rig_sites() {
  std::vector<Site> sites;
  for (int j = 0; j < 3; ++j) {
    const double c = kCreases[j];
    for (int k = 0; k < kCreaseLine; ++k)
      sites.push_back({Site::CreaseLine, capsule_point(c, 2 * kPi * (k + 0.5) / kCreaseLine), j});
    for (double side : {-kCreaseSideGap, kCreaseSideGap})
      for (int k = 0; k < kCreaseSide; ++k)
        sites.push_back({Site::Surface, capsule_point(c + side * kRadius, 2 * kPi * (k + 0.25) / kCreaseSide)});
  }
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int b = 0; b < 4; ++b)
    for (int i = 1; i <= kInsidePerBone; ++i) {
      const double y = kBoneEnds[b] + (kBoneEnds[b + 1] - kBoneEnds[b]) * i / (kInsidePerBone + 1);
      const double a = golden * (b * kInsidePerBone + i);
      sites.push_back({Site::Inside, {0.3 * kRadius * std::cos(a), y, 0.3 * kRadius * std::sin(a)}});
    }
  // The rest on a Fibonacci lattice: the capsule's area is uniform in y (Archimedes), so this is
  // an even spread over the whole surface, caps included.
  const std::size_t n = kControls - sites.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double y = -kRadius + (i + 0.5) / n * (kLength + 2 * kRadius);
    sites.push_back({i % kConstraintEvery == 2 ? Site::Surface : Site::Shell, capsule_point(y, golden * i)});
  }
  return sites;
}

void pose_scene(Scene& s, const std::vector<Site>& sites) {
  s.bone_pose.assign(1, Affine{});
  std::vector<Affine> joint;
  for (int j = 0; j < 3; ++j) {
    joint.push_back(rotation_about({0, kCreases[j], 0}, kFlexAxis, kFlexDegrees[j]));
    s.bone_pose.push_back(s.bone_pose.back() * joint.back());
  }
  for (std::size_t k = 0; k < s.controls.size(); ++k) {
    const glm::dvec3& p = s.controls[k].rest;
    const int j = sites[k].crease;
    // Crease lines turn by half their joint's angle, as a rig's wrinkle points do.
    const Affine t = j >= 0 ? s.bone_pose[j] * rotation_about({0, kCreases[j], 0}, kFlexAxis, kFlexDegrees[j] / 2)
                            : s.bone_pose[bone_at(p.y)];
    s.pose.positions.push_back(t(p));
    s.pose.jacobians.push_back(t.linear);
  }
}

}  // namespace

Scene make_scene(std::size_t vertices) {
  if (vertices < 2000) throw std::invalid_argument("the benchmark scene needs at least 2000 vertices");
  Scene s;
  s.radius = kRadius;
  s.length = kLength;
  s.creases.assign(std::begin(kCreases), std::end(kCreases));
  for (int b = 0; b < 4; ++b) s.bones.push_back({{0, kBoneEnds[b], 0}, {0, kBoneEnds[b + 1], 0}});

  s.mesh = plain_capsule(vertices);
  const std::vector<glm::dvec3> plain = s.mesh.positions;
  for (glm::dvec3& p : s.mesh.positions) {
    const glm::dvec3 axis{0, std::clamp(p.y, 0.0, kLength), 0};
    const glm::dvec3 d = p - axis;
    p = axis + d * radial_scale(p.y, glm::normalize(d));
  }
  s.normals = vertex_normals(s.mesh);

  std::vector<Site> candidates = rig_sites();
  std::vector<glm::dvec3> targets;
  for (const Site& c : candidates) targets.push_back(c.target);
  targets.push_back(capsule_point((kCreases[0] + kCreases[1]) / 2, 1.0));  // the probe's vertex
  const std::vector<int> nearest = nearest_vertices(plain, targets);

  // Each surface site claims its vertex; a constraint site whose vertex is taken becomes a shell
  // point, a shell point whose vertex is taken is dropped (both only on coarse meshes).
  std::set<int> constrained, shelled;
  std::vector<Site> sites;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    Site site = candidates[i];
    const int v = nearest[i];
    if (site.role == Site::Inside) {
      s.controls.push_back({site.target, PointKind::Standard, 1.0, std::nullopt});
    } else if (site.role != Site::Shell && constrained.insert(v).second) {
      s.controls.push_back({s.mesh.positions[v], PointKind::Constraint, 1.0, v});
      ++s.constraint_count;
    } else if (shelled.insert(v).second) {
      site.role = Site::Shell, site.crease = -1;
      const glm::dvec3 p = s.mesh.positions[v] + s.normals[v] * (kShellOffset * kRadius);
      s.controls.push_back({p, PointKind::Standard, 1.0, std::nullopt});
    } else {
      continue;
    }
    sites.push_back(site);
  }
  const int probe = nearest.back();
  s.probe = {s.mesh.positions[probe] + s.normals[probe] * (kProbeOffset * kRadius), PointKind::Standard, 1.0,
             std::nullopt};
  pose_scene(s, sites);
  return s;
}

std::size_t scene_vertex_target() {
  const char* env = std::getenv("HANDRIG_BENCH_VERTICES");
  if (!env || !*env) return 100000;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(env, &end, 10);
  if (*end != '\0' || n < 2000)
    throw std::invalid_argument(std::string("HANDRIG_BENCH_VERTICES must be an integer >= 2000, got ") + env);
  return static_cast<std::size_t>(n);
}

const Scene& shared_scene() {
  static const Scene scene = make_scene(scene_vertex_target());
  return scene;
}

DffdOptions bench_options(int degree, int threads) {
  DffdOptions options;
  options.degree = degree;
  options.threads = threads;
  return options;
}

const Deformer& shared_deformer(int degree) {
  static std::map<int, Deformer> frozen;
  auto it = frozen.find(degree);
  if (it == frozen.end()) {
    const Scene& s = shared_scene();
    it = frozen.emplace(degree, Deformer(s.mesh.positions, s.controls, bench_options(degree, 0)))
             .first;
  }
  return it->second;
}

double mean_neighbours(const Deformer& deformer) {
  std::size_t rows = 0, entries = 0;
  for (std::size_t v = 0; v < deformer.vertex_count(); ++v)
    if (deformer.binding(static_cast<int>(v)) == VertexBinding::Free) {
      ++rows;
      entries += deformer.row(static_cast<int>(v)).size();
    }
  return rows ? static_cast<double>(entries) / rows : 0.0;
}

}  // namespace handrig::bench
