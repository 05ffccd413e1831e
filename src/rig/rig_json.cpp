#include "rig/rig_json.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "dffd/box3.h"
#include "dffd/delaunay.h"
#include "dffd/error.h"

namespace handrig {
namespace {

using Ordered = nlohmann::ordered_json;

Ordered vec3_json(const glm::dvec3& v) { return Ordered::array({v.x, v.y, v.z}); }

}  // namespace

std::string format_number(double x, int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

std::string format_vec3(const glm::dvec3& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.9g, %.9g, %.9g)", p.x, p.y, p.z);
  return buffer;
}

std::string resolve_mesh_path(const JsonValue& field, const std::string& file_path) {
  const std::string written = field.string();
  if (written.empty()) field.fail("expected the path of a mesh file, got an empty string");
  namespace fs = std::filesystem;
  fs::path path(written);
  if (path.is_relative()) path = fs::path(file_path).parent_path() / path;
  path = path.lexically_normal();
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) field.fail("mesh file " + path.string() + " does not exist");
  if (fs::is_directory(status)) field.fail("mesh file " + path.string() + " is a directory");
  return path.string();
}

DffdOptions read_dffd_settings(const JsonValue& settings) {
  settings.expect_object();
  DffdOptions options;
  if (const auto degree = settings.find("degree")) {
    if (!degree->is_number()) degree->fail("degree must be 1 or 3, got " + degree->type_name());
    const double d = degree->number();
    if (d != 1 && d != 3) degree->fail("degree must be 1 or 3, got " + format_number(d));
    options.degree = static_cast<int>(d);
  }
  if (const auto cage = settings.find("cage")) {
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

Ordered dffd_settings_json(const DffdOptions& options) {
  Ordered cage = options.cage.enabled ? Ordered{{"kind", "box"}, {"scale", options.cage.scale}} : Ordered{{"kind", "none"}};
  return Ordered{{"degree", options.degree}, {"cage", cage}};
}

Skeleton read_joints(const JsonValue& list) {
  const std::vector<JsonValue> items = list.elements();
  if (items.empty()) list.fail("a skeleton needs at least one joint");
  std::vector<Joint> joints(items.size());
  std::unordered_map<std::string, int> index, source_index;
  std::vector<std::optional<JsonValue>> parent_fields(items.size());
  for (std::size_t j = 0; j < items.size(); ++j) {
    const JsonValue& item = items[j];
    item.expect_object();
    const JsonValue name = item.at("name");
    joints[j].name = name.string();
    if (joints[j].name.empty()) name.fail("a joint needs a name");
    if (const auto [it, fresh] = index.emplace(joints[j].name, static_cast<int>(j)); !fresh)
      name.fail("duplicate joint name \"" + joints[j].name + "\" (also " + json_pointer_index(list.pointer(), it->second) + ")");
    joints[j].center = item.at("center").vec3();
    const JsonValue dofs = item.at("dofs");
    const std::vector<JsonValue> dof_items = dofs.elements();
    if (dof_items.empty() || dof_items.size() > 2)
      dofs.fail("a joint has one or two degrees of freedom, got " + std::to_string(dof_items.size()));
    for (const JsonValue& d : dof_items) {
      d.expect_object();
      Dof dof;
      const JsonValue dof_name = d.at("name");
      dof.name = dof_name.string();
      if (dof.name.empty()) dof_name.fail("a DOF needs a name");
      for (const Dof& other : joints[j].dofs)
        if (other.name == dof.name) dof_name.fail("duplicate DOF name \"" + dof.name + "\" in joint " + joints[j].name);
      const JsonValue axis = d.at("axis");
      const glm::dvec3 a = axis.vec3();
      if (!(glm::length(a) > 1e-12)) axis.fail("zero-length axis");
      dof.axis = std::abs(glm::length(a) - 1) < 1e-12 ? a : glm::normalize(a);  // unit axes round-trip bit for bit
      dof.min = d.at("min").number();
      dof.max = d.at("max").number();
      if (!(dof.min <= dof.max))
        d.fail("min (" + format_number(dof.min) + ") is greater than max (" + format_number(dof.max) + ")");
      joints[j].dofs.push_back(dof);
    }
    parent_fields[j] = item.find("parent");
    if (const auto source = item.find("source_name")) {
      joints[j].source_name = source->string();
      if (joints[j].source_name.empty()) source->fail("a source name, when given, must not be empty");
      if (const auto [it, fresh] = source_index.emplace(joints[j].source_name, static_cast<int>(j)); !fresh)
        source->fail("duplicate source name \"" + joints[j].source_name + "\" (also " + json_pointer_index(list.pointer(), it->second) + ")");
    }
  }
  for (std::size_t j = 0; j < items.size(); ++j) {
    if (!parent_fields[j]) continue;
    const std::string parent = parent_fields[j]->string();
    const auto it = index.find(parent);
    if (it == index.end()) parent_fields[j]->fail("joint \"" + parent + "\" does not exist");
    if (it->second == static_cast<int>(j)) parent_fields[j]->fail("a joint cannot be its own parent");
    joints[j].parent = it->second;
  }
  for (std::size_t j = 0; j < items.size(); ++j) {
    std::size_t steps = 0;
    for (int k = joints[j].parent; k >= 0; k = joints[k].parent)
      if (++steps > joints.size())
        parent_fields[j]->fail("the parents of joint " + joints[j].name + " form a cycle");
  }
  return Skeleton(std::move(joints));
}

Ordered joints_json(const Skeleton& skeleton) {
  Ordered list = Ordered::array();
  for (const Joint& joint : skeleton.joints()) {
    Ordered dofs = Ordered::array();
    for (const Dof& d : joint.dofs)
      dofs.push_back(Ordered{{"name", d.name}, {"axis", vec3_json(d.axis)}, {"min", d.min}, {"max", d.max}});
    Ordered item{{"name", joint.name},
                 {"parent", joint.parent < 0 ? Ordered(nullptr) : Ordered(skeleton.joint(joint.parent).name)},
                 {"center", vec3_json(joint.center)},
                 {"dofs", dofs}};
    if (!joint.source_name.empty()) item["source_name"] = joint.source_name;
    list.push_back(item);
  }
  return list;
}

PoseAngles read_pose_angles(const JsonValue& pose, const Skeleton& skeleton) {
  pose.expect_object();
  PoseAngles out;
  for (auto it = pose.json().begin(); it != pose.json().end(); ++it) {
    const JsonValue joint = pose.at(it.key());
    const std::optional<int> j = skeleton.find(it.key());
    if (!j) joint.fail("joint \"" + it.key() + "\" does not exist");
    joint.expect_object();
    for (auto d = joint.json().begin(); d != joint.json().end(); ++d) {
      const JsonValue angle = joint.at(d.key());
      if (!skeleton.find_dof(*j, d.key())) angle.fail("joint " + it.key() + " has no DOF \"" + d.key() + "\"");
      out[it.key()][d.key()] = angle.number();
    }
  }
  return out;
}

Ordered pose_json(const PoseAngles& pose) {
  Ordered out = Ordered::object();
  for (const auto& [joint, dofs] : pose) {
    Ordered angles = Ordered::object();
    for (const auto& [dof, angle] : dofs) angles[dof] = angle;
    out[joint] = angles;
  }
  return out;
}

void check_control_geometry(const JsonValue& list, const std::vector<glm::dvec3>& positions,
                            const std::function<std::string(std::size_t)>& pointer_of) {
  if (positions.size() < 4) list.fail("DFFD needs at least 4 control points, got " + std::to_string(positions.size()));
  std::vector<std::size_t> order(positions.size());
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](std::size_t i) { return std::array{positions[i].x, positions[i].y, positions[i].z}; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (positions[order[k]] == positions[order[k - 1]]) {
      const auto [a, b] = std::minmax(order[k], order[k - 1]);
      throw_json_error(list.file_name(), pointer_of(b), "at the same place as " + pointer_of(a) + " " + format_vec3(positions[a]));
    }
  try {
    check_triangulable(positions, {});
  } catch (const InputError& e) {
    list.fail(e.what());
  }
}

void check_constraints_on_mesh(const std::string& file, const std::string& mesh_path, const Mesh& mesh,
                               std::span<const ControlPoint> controls,
                               const std::function<std::string(std::size_t)>& pointer_of,
                               const std::string& vertex_field, const std::string& position_field) {
  constexpr double kTolerance = 1e-6;  // relative to the mesh's box diagonal
  if (mesh.vertex_count() == 0) throw InputError(file + ": the mesh " + mesh_path + " has no vertices");
  Box3 box;
  for (const glm::dvec3& p : mesh.positions) box.extend(p);
  const double tolerance = kTolerance * box.diagonal();
  std::vector<int> owner(mesh.vertex_count(), -1);
  for (std::size_t k = 0; k < controls.size(); ++k) {
    const ControlPoint& c = controls[k];
    if (!c.vertex) continue;
    const int v = *c.vertex;
    const std::string at = pointer_of(k);
    if (static_cast<std::size_t>(v) >= mesh.vertex_count())
      throw_json_error(file, at + vertex_field,
                       "vertex " + std::to_string(v) + " is out of range: the mesh " + mesh_path + " has " +
                           std::to_string(mesh.vertex_count()) + " vertices");
    if (owner[v] >= 0)
      throw_json_error(file, at + vertex_field, "vertex " + std::to_string(v) + " is already bound to " + pointer_of(owner[v]));
    owner[v] = static_cast<int>(k);
    const double d = glm::distance(c.rest, mesh.positions[v]);
    if (!(d <= tolerance))
      throw_json_error(file, at + position_field,
                       "a constraint point must sit on its vertex: vertex " + std::to_string(v) + " is at " +
                           format_vec3(mesh.positions[v]) + ", " + format_number(d, 3) + " away (tolerance " +
                           format_number(tolerance, 3) + ", 1e-6 of the mesh size)");
  }
}

}  // namespace handrig
