#include "rig/dffd_job.h"

#include "mesh/vertex_weld.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>

#include "dffd/delaunay.h"
#include "dffd/error.h"
#include "mesh/mesh_io.h"
#include "rig/json_reader.h"
#include "rig/rig_json.h"

namespace handrig {
namespace {

constexpr const char* kFormat = "handrig-dffd-job";
constexpr int kMajorVersion = 1;

std::string point_pointer(std::size_t k) { return json_pointer_index("/control_points", k); }

/// One element of `control_points`: its rest point and its deformed state.
void read_control_point(const JsonValue& value, ControlPoint& point, glm::dvec3& deformed, std::optional<glm::dmat3>& jacobian) {
  value.expect_object();
  point.rest = value.at("rest").vec3();
  deformed = value.at("deformed").vec3();
  if (const auto weight = value.find("weight")) {
    point.weight = weight->weight();
  }
  if (const auto matrix = value.find("jacobian")) {
    const std::vector<double> m = matrix->numbers(9);
    jacobian.emplace();  // the file is row-major, glm::dmat3 column-major
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) (*jacobian)[c][r] = m[3 * r + c];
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

}  // namespace

DffdJob read_dffd_job(const std::string& path) {
  const JsonFile file = JsonFile::read(path);
  file.check_header(kFormat, kMajorVersion);
  const JsonValue root = file.root();
  DffdJob job;
  job.path = path;
  job.mesh_path = resolve_mesh_path(root.at("mesh"), path);
  job.options = read_dffd_settings(root);
  const JsonValue list = root.at("control_points");
  const std::vector<JsonValue> points = list.elements();
  job.controls.resize(points.size());
  job.pose.positions.resize(points.size());
  job.pose.jacobians.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    read_control_point(points[k], job.controls[k], job.pose.positions[k], job.pose.jacobians[k]);
  std::vector<glm::dvec3> rest;
  for (const ControlPoint& c : job.controls) rest.push_back(c.rest);
  check_control_geometry(list, rest, [](std::size_t k) { return point_pointer(k) + "/rest"; });
  return job;
}

void check_dffd_job_mesh(const DffdJob& job, const Mesh& mesh) {
  check_constraints_on_mesh(job.path, job.mesh_path, mesh, job.controls, [](std::size_t k) { return point_pointer(k); },
                            "/constraint_vertex", "/rest");
}

Mesh apply_dffd_job(const DffdJob& job, const Mesh& rest) {
  Mesh out = rest;
  try {
    const Deformer deformer(rest.positions, job.controls, job.options);
    out.positions = deformer.deform(job.pose);
    close_seams(weld_equal_positions(rest.positions), out.positions);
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
