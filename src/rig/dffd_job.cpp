#include "rig/dffd_job.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>

#include "dffd/delaunay.h"
#include "dffd/error.h"
#include "mesh/mesh_io.h"
#include "rig/json_reader.h"

namespace handrig {
namespace {

constexpr const char* kFormat = "handrig-dffd-job";
constexpr int kMajorVersion = 1;
/// A constraint point may be this far from its vertex, relative to the mesh's box diagonal.
constexpr double kConstraintTolerance = 1e-6;

std::string point_pointer(std::size_t k) { return json_pointer_index("/control_points", k); }

std::string format_vec3(const Vec3& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.9g, %.9g, %.9g)", p.x, p.y, p.z);
  return buffer;
}

std::string format_number(double x, int digits = 9) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

/// The mesh path: relative to the job file's folder unless absolute. Must name a file.
std::string read_mesh_path(const JsonValue& root, const std::string& job_path) {
  const JsonValue field = root.at("mesh");
  const std::string written = field.string();
  if (written.empty()) field.fail("expected the path of a mesh file, got an empty string");
  namespace fs = std::filesystem;
  fs::path path(written);
  if (path.is_relative()) path = fs::path(job_path).parent_path() / path;
  path = path.lexically_normal();
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) field.fail("mesh file " + path.string() + " does not exist");
  if (fs::is_directory(status)) field.fail("mesh file " + path.string() + " is a directory");
  return path.string();
}

DffdOptions read_options(const JsonValue& root) {
  DffdOptions options;
  if (const auto degree = root.find("degree")) {
    if (!degree->is_number()) degree->fail("degree must be 1 or 3, got " + degree->type_name());
    const double d = degree->number();
    if (d != 1 && d != 3) degree->fail("degree must be 1 or 3, got " + format_number(d));
    options.degree = static_cast<int>(d);
  }
  if (const auto cage = root.find("cage")) {
    const JsonValue kind = cage->at("kind");
    const std::string name = kind.string();
    if (name == "none") {
      options.cage.enabled = false;
    } else if (name == "box") {
      if (const auto scale = cage->find("scale")) {
        options.cage.scale = scale->number();
        if (!(options.cage.scale > 1))
          scale->fail("cage scale must be greater than 1, got " + format_number(options.cage.scale));
      }
    } else {
      kind.fail("expected \"box\" or \"none\", got \"" + name + "\"");
    }
  }
  return options;
}

/// One element of `control_points`: its rest point and its deformed state.
void read_control_point(const JsonValue& value, ControlPoint& point, Vec3& deformed, std::optional<Mat3>& jacobian) {
  value.expect_object();
  point.rest = value.at("rest").vec3();
  deformed = value.at("deformed").vec3();
  if (const auto weight = value.find("weight")) {
    point.weight = weight->number();
    if (!(point.weight > 0)) weight->fail("weight must be greater than 0, got " + format_number(point.weight));
  }
  if (const auto matrix = value.find("jacobian")) {
    const std::vector<double> m = matrix->numbers(9);
    jacobian.emplace();
    std::copy(m.begin(), m.end(), jacobian->m.begin());
  }
  const auto vertex = value.find("constraint_vertex");
  if (vertex) {
    point.vertex = vertex->int_in(0, std::numeric_limits<int>::max());
    point.kind = PointKind::Constraint;
  }
  if (const auto kind = value.find("kind")) {
    const std::string name = kind->string();
    const std::optional<PointKind> parsed = point_kind_from_string(name);
    if (!parsed) kind->fail("expected \"standard\" or \"inflation\", got \"" + name + "\"");
    if (*parsed == PointKind::Constraint && !vertex)
      kind->fail("a constraint point needs \"constraint_vertex\", the mesh vertex it is bound to");
    if (*parsed != PointKind::Constraint && vertex)
      kind->fail("a point with \"constraint_vertex\" is a constraint point, not " + name);
    point.kind = *parsed;
  }
}

/// At least 4 points, no two at one place, not all in one plane (the Delaunay's own check, exact).
void check_control_geometry(const JsonValue& list, const std::vector<ControlPoint>& controls) {
  if (controls.size() < 4) list.fail("DFFD needs at least 4 control points, got " + std::to_string(controls.size()));
  std::vector<std::size_t> order(controls.size());
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](std::size_t i) { return std::array{controls[i].rest.x, controls[i].rest.y, controls[i].rest.z}; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (controls[order[k]].rest == controls[order[k - 1]].rest) {
      const auto [a, b] = std::minmax(order[k], order[k - 1]);
      throw_json_error(list.file_name(), point_pointer(b) + "/rest",
                       "at the same place as " + point_pointer(a) + " " + format_vec3(controls[a].rest));
    }
  std::vector<Vec3> rest;
  for (const ControlPoint& c : controls) rest.push_back(c.rest);
  try {
    check_triangulable(rest, {});
  } catch (const InputError& e) {
    list.fail(e.what());
  }
}

}  // namespace

DffdJob read_dffd_job(const std::string& path) {
  const JsonFile file = JsonFile::read(path);
  file.check_header(kFormat, kMajorVersion);
  const JsonValue root = file.root();
  DffdJob job;
  job.path = path;
  job.mesh_path = read_mesh_path(root, path);
  job.options = read_options(root);
  const JsonValue list = root.at("control_points");
  const std::vector<JsonValue> points = list.elements();
  job.controls.resize(points.size());
  job.pose.positions.resize(points.size());
  job.pose.jacobians.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    read_control_point(points[k], job.controls[k], job.pose.positions[k], job.pose.jacobians[k]);
  check_control_geometry(list, job.controls);
  return job;
}

void check_dffd_job_mesh(const DffdJob& job, const Mesh& mesh) {
  if (mesh.vertex_count() == 0) throw_json_error(job.path, "/mesh", "the mesh " + job.mesh_path + " has no vertices");
  Box3 box;
  for (const Vec3& p : mesh.positions) box.extend(p);
  const double tolerance = kConstraintTolerance * box.diagonal();
  std::vector<int> owner(mesh.vertex_count(), -1);
  for (std::size_t k = 0; k < job.controls.size(); ++k) {
    const ControlPoint& c = job.controls[k];
    if (!c.vertex) continue;
    const int v = *c.vertex;
    const std::string at = point_pointer(k);
    if (static_cast<std::size_t>(v) >= mesh.vertex_count())
      throw_json_error(job.path, at + "/constraint_vertex",
                       "vertex " + std::to_string(v) + " is out of range: the mesh " + job.mesh_path + " has " +
                           std::to_string(mesh.vertex_count()) + " vertices");
    if (owner[v] >= 0)
      throw_json_error(job.path, at + "/constraint_vertex",
                       "vertex " + std::to_string(v) + " is already bound to " + point_pointer(owner[v]));
    owner[v] = static_cast<int>(k);
    const double d = distance(c.rest, mesh.positions[v]);
    if (!(d <= tolerance))
      throw_json_error(job.path, at + "/rest",
                       "a constraint point must sit on its vertex: vertex " + std::to_string(v) + " is at " +
                           format_vec3(mesh.positions[v]) + ", " + format_number(d, 3) + " away (tolerance " +
                           format_number(tolerance, 3) + ", 1e-6 of the mesh size)");
  }
}

Mesh apply_dffd_job(const DffdJob& job, const Mesh& rest) {
  Mesh out = rest;
  try {
    const Deformer deformer(rest.positions, job.controls, job.options);
    out.positions = deformer.deform(job.pose);
  } catch (const InputError& e) {
    throw InputError(job.path + ": " + e.what());
  }
  out.normals.clear();
  out.normal_triangles.clear();
  return out;
}

Mesh run_dffd_job(const DffdJob& job) {
  Mesh rest;
  try {
    rest = read_mesh(job.mesh_path);
  } catch (const InputError& e) {
    throw_json_error(job.path, "/mesh", e.what());
  }
  check_dffd_job_mesh(job, rest);
  return apply_dffd_job(job, rest);
}

}  // namespace handrig
