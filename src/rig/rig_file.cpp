#include "rig/rig_file.h"

#include <filesystem>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include <nlohmann/json.hpp>

#include "dffd/error.h"
#include "mesh/mesh_io.h"
#include "rig/json_reader.h"
#include "rig/json_writer.h"
#include "rig/rig_json.h"

namespace handrig {
namespace {

constexpr const char* kFormat = "handrig-rig";
constexpr int kMajorVersion = 1;
constexpr const char* kVersion = "1.0";

using Ordered = nlohmann::ordered_json;

std::string point_pointer(std::size_t k) { return json_pointer_index("/control_points", k); }

RigPoint read_point(const JsonValue& value) {
  value.expect_object();
  RigPoint p;
  p.id = value.at("id").int_in(0, std::numeric_limits<int>::max());
  const JsonValue kind = value.at("kind");
  const std::optional<PointKind> parsed = point_kind_from_string(kind.string());
  if (!parsed) kind.fail("expected \"standard\", \"constraint\" or \"inflation\", got \"" + kind.string() + "\"");
  p.kind = *parsed;
  p.position = value.at("position").vec3();
  if (const auto weight = value.find("weight")) {
    p.weight = weight->weight();
  }
  const auto vertex = value.find("vertex");
  if (p.kind == PointKind::Constraint && !vertex)
    value.fail("a constraint point needs \"vertex\", the mesh vertex it sits on");
  if (vertex) {
    if (p.kind != PointKind::Constraint) vertex->fail("only constraint points are bound to a vertex");
    p.vertex = vertex->int_in(0, std::numeric_limits<int>::max());
  }
  if (const auto triangle = value.find("triangle")) p.triangle = triangle->int_in(0, std::numeric_limits<int>::max());
  if (const auto offset = value.find("offset")) p.offset = offset->number();
  return p;
}

/// Resolves the id lists of wrinkles against the control points.
class PointIds {
 public:
  PointIds(const std::vector<RigPoint>& points, const JsonValue& list) {
    const std::vector<JsonValue> items = list.elements();
    for (std::size_t k = 0; k < points.size(); ++k)
      if (const auto [it, fresh] = index_.emplace(points[k].id, k); !fresh)
        items[k].at("id").fail("duplicate control point id " + std::to_string(points[k].id) + " (also " +
                               point_pointer(it->second) + ")");
    points_ = &points;
  }
  /// The id in `value`, which must name a control point.
  int read(const JsonValue& value) const {
    const int id = value.int_in(0, std::numeric_limits<int>::max());
    if (!index_.count(id)) value.fail("control point " + std::to_string(id) + " does not exist");
    return id;
  }
  std::vector<int> read_list(const JsonValue& value) const {
    std::vector<int> ids;
    std::unordered_set<int> seen;
    for (const JsonValue& e : value.elements()) {
      ids.push_back(read(e));
      if (!seen.insert(ids.back()).second) e.fail("control point " + std::to_string(ids.back()) + " is listed twice");
    }
    return ids;
  }
  const RigPoint& point(int id) const { return (*points_)[index_.at(id)]; }

 private:
  std::unordered_map<int, std::size_t> index_;
  const std::vector<RigPoint>* points_ = nullptr;
};

InflationCurve read_curve(const JsonValue& value) {
  InflationCurve curve;
  const std::vector<JsonValue> knots = value.elements();
  if (knots.empty()) value.fail("an inflation curve needs at least one [angle, weight] knot");
  for (const JsonValue& knot : knots) {
    const std::vector<double> pair = knot.numbers(2);
    if (!curve.empty() && !(pair[0] > curve.back().first))
      knot.fail("the curve's angles must increase: " + format_number(pair[0]) + " follows " + format_number(curve.back().first));
    if (!(pair[1] > 0)) knot.fail("an inflation weight must be greater than 0, got " + format_number(pair[1]));
    knot.elements(2)[1].weight();
    curve.emplace_back(pair[0], pair[1]);
  }
  return curve;
}

Wrinkle read_wrinkle(const JsonValue& value, const Skeleton& skeleton, const PointIds& ids) {
  value.expect_object();
  Wrinkle w;
  const JsonValue name = value.at("name");
  w.name = name.string();
  if (w.name.empty()) name.fail("a wrinkle needs a name");
  const JsonValue joint = value.at("joint");
  w.joint = joint.string();
  const std::optional<int> j = skeleton.find(w.joint);
  if (!j) joint.fail("joint \"" + w.joint + "\" does not exist");
  if (const auto dof = value.find("dof")) {
    w.dof = dof->string();
    if (!skeleton.find_dof(*j, *w.dof)) dof->fail("joint " + w.joint + " has no DOF \"" + *w.dof + "\"");
  }
  if (const auto points = value.find("wrinkle_points")) w.wrinkle_points = ids.read_list(*points);
  if (const auto closed = value.find("closed")) {
    w.closed = closed->boolean();
    if (w.closed && w.wrinkle_points.size() < 3)
      closed->fail("a closed wrinkle line needs at least 3 points, got " + std::to_string(w.wrinkle_points.size()));
  }
  const auto axis_points = value.find("axis_points");
  const auto axis_from = value.find("axis_from");
  if (axis_points && axis_from) value.fail("a wrinkle has either \"axis_points\" or \"axis_from\", not both");
  if (!axis_points && !axis_from) value.fail("a wrinkle needs \"axis_points\" or \"axis_from\" (its axis)");
  if (axis_points) {
    const std::vector<JsonValue> pair = axis_points->elements(2);
    const int a = ids.read(pair[0]);
    const int b = ids.read(pair[1]);
    for (std::size_t k = 0; k < 2; ++k) {
      const int id = k == 0 ? a : b;
      if (std::find(w.wrinkle_points.begin(), w.wrinkle_points.end(), id) == w.wrinkle_points.end())
        pair[k].fail("axis point " + std::to_string(id) + " is not one of the wrinkle's points");
    }
    if (a == b || ids.point(a).position == ids.point(b).position)
      axis_points->fail("zero-length axis: both axis points are at " + format_vec3(ids.point(a).position));
    w.axis_points = std::pair{a, b};
  } else {
    w.axis_from = axis_from->string();
    if (*w.axis_from == w.name) axis_from->fail("a wrinkle cannot take its axis from itself");
  }
  if (const auto influenced = value.find("influenced_points")) w.influenced_points = ids.read_list(*influenced);
  const auto inflation = value.find("inflation_point");
  if (inflation) {
    w.inflation_point = ids.read(*inflation);
    if (ids.point(*w.inflation_point).kind != PointKind::Inflation)
      inflation->fail("control point " + std::to_string(*w.inflation_point) + " is a " +
                      to_string(ids.point(*w.inflation_point).kind) + " point, not an inflation point");
  }
  if (const auto curve = value.find("inflation_curve")) {
    if (!inflation) curve->fail("an inflation curve needs an \"inflation_point\"");
    w.inflation_curve = read_curve(*curve);
  }
  return w;
}

/// Names unique, `axis_from` names a wrinkle and leads to axis points without a cycle, no point is
/// the inflation point of two wrinkles.
void check_wrinkle_links(const std::vector<Wrinkle>& wrinkles, const JsonValue& list) {
  const std::vector<JsonValue> items = list.elements();
  std::unordered_map<std::string, std::size_t> index;
  std::unordered_map<int, std::size_t> inflation_owner;
  for (std::size_t k = 0; k < wrinkles.size(); ++k) {
    if (const auto [it, fresh] = index.emplace(wrinkles[k].name, k); !fresh)
      items[k].at("name").fail("duplicate wrinkle name \"" + wrinkles[k].name + "\" (also " +
                               json_pointer_index(list.pointer(), it->second) + ")");
    if (const auto p = wrinkles[k].inflation_point)
      if (const auto [it, fresh] = inflation_owner.emplace(*p, k); !fresh)
        items[k].at("inflation_point").fail("control point " + std::to_string(*p) + " is already the inflation point of " +
                                            json_pointer_index(list.pointer(), it->second));
  }
  for (std::size_t k = 0; k < wrinkles.size(); ++k) {
    if (!wrinkles[k].axis_from) continue;
    const JsonValue field = items[k].at("axis_from");
    std::size_t at = k;
    for (std::size_t steps = 0; wrinkles[at].axis_from; ++steps) {
      const auto it = index.find(*wrinkles[at].axis_from);
      if (it == index.end()) {
        if (at == k) field.fail("wrinkle \"" + *wrinkles[at].axis_from + "\" does not exist");
        break;  // reported at its own wrinkle
      }
      if (steps > wrinkles.size()) field.fail("the wrinkles' axis_from links form a cycle");
      at = it->second;
    }
  }
}

Rig rig_from_file(const JsonFile& file) {
  const std::string& name = file.name();
  file.check_header(kFormat, kMajorVersion);
  const JsonValue root = file.root();
  Rig rig;
  const JsonValue mesh = root.at("mesh");
  mesh.expect_object();
  rig.mesh_path = mesh.at("path").string();
  resolve_mesh_path(mesh.at("path"), name);
  if (const auto n = mesh.find("name")) rig.mesh_name = n->string();
  if (const auto up = mesh.find("up_axis")) rig.up_axis = up->string();
  if (const auto units = root.find("units")) {
    rig.units = units->string();
    if (rig.units != "m" && rig.units != "cm" && rig.units != "mm" && rig.units != "in")
      throw_json_error(name, "/units", "\"" + rig.units + "\" is not a unit: use \"m\", \"cm\", \"mm\" or \"in\"");
  }
  if (const auto hand = root.find("hand")) {
    const std::string side = hand->string();
    if (side != "right" && side != "left") throw_json_error(name, "/hand", "\"" + side + "\" is neither \"right\" nor \"left\"");
    rig.left = side == "left";
  }
  if (const auto dffd = root.find("dffd")) rig.dffd = read_dffd_settings(*dffd);

  const JsonValue list = root.at("control_points");
  for (const JsonValue& item : list.elements()) rig.points.push_back(read_point(item));
  const PointIds ids(rig.points, list);
  std::vector<glm::dvec3> positions;
  for (const RigPoint& p : rig.points) positions.push_back(p.position);
  check_control_geometry(list, positions, [](std::size_t k) { return point_pointer(k) + "/position"; });

  const JsonValue skeleton = root.at("skeleton");
  skeleton.expect_object();
  rig.skeleton = read_joints(skeleton.at("joints"));

  if (const auto wrinkles = root.find("wrinkles")) {
    for (const JsonValue& item : wrinkles->elements()) rig.wrinkles.push_back(read_wrinkle(item, rig.skeleton, ids));
    check_wrinkle_links(rig.wrinkles, *wrinkles);
  }
  if (const auto pose = root.find("pose")) rig.pose = read_pose_angles(*pose, rig.skeleton);
  return rig;
}

}  // namespace

Rig read_rig(const std::string& path) { return rig_from_file(JsonFile::read(path)); }
Rig parse_rig(const std::string& text, const std::string& name) { return rig_from_file(JsonFile::parse(text, name)); }

void check_rig_mesh(const Rig& rig, const Mesh& mesh, const std::string& file) {
  const std::string mesh_path = rig.mesh_path;
  check_constraints_on_mesh(file, mesh_path, mesh, rig.control_points(), [](std::size_t k) { return point_pointer(k); },
                            "/vertex", "/position");
  for (std::size_t k = 0; k < rig.points.size(); ++k)
    if (const auto t = rig.points[k].triangle; t && static_cast<std::size_t>(*t) >= mesh.face_count())
      throw_json_error(file, point_pointer(k) + "/triangle",
                       "triangle " + std::to_string(*t) + " is out of range: the mesh " + mesh_path + " has " +
                           std::to_string(mesh.face_count()) + " triangles");
}

LoadedRig load_rig(const std::string& path) {
  LoadedRig loaded;
  loaded.path = path;
  loaded.rig = read_rig(path);
  namespace fs = std::filesystem;
  fs::path mesh(loaded.rig.mesh_path);
  if (mesh.is_relative()) mesh = fs::path(path).parent_path() / mesh;
  loaded.mesh_file = mesh.lexically_normal().string();
  try {
    MeshFile file = read_mesh_file(loaded.mesh_file, {loaded.rig.mesh_name});
    loaded.mesh = std::move(file.mesh);
    if (!file.info.base_colour.rgba.empty())
      loaded.base_colour = std::make_shared<const MeshFileInfo::Image>(std::move(file.info.base_colour));
  } catch (const InputError& e) {
    throw_json_error(path, "/mesh/path", e.what());
  }
  check_rig_mesh(loaded.rig, loaded.mesh, path);
  return loaded;
}

std::string rig_text(const Rig& rig) {
  Ordered points = Ordered::array();
  for (const RigPoint& p : rig.points) {
    Ordered point{{"id", p.id},
                  {"kind", to_string(p.kind)},
                  {"position", Ordered::array({p.position.x, p.position.y, p.position.z})},
                  {"weight", p.weight}};
    if (p.vertex) point["vertex"] = *p.vertex;
    if (p.triangle) point["triangle"] = *p.triangle;
    if (p.offset) point["offset"] = *p.offset;
    points.push_back(point);
  }
  Ordered wrinkles = Ordered::array();
  for (const Wrinkle& w : rig.wrinkles) {
    Ordered item{{"name", w.name}, {"joint", w.joint}};
    if (w.dof) item["dof"] = *w.dof;
    item["wrinkle_points"] = w.wrinkle_points;
    item["closed"] = w.closed;
    if (w.axis_points) item["axis_points"] = Ordered::array({w.axis_points->first, w.axis_points->second});
    if (w.axis_from) item["axis_from"] = *w.axis_from;
    item["influenced_points"] = w.influenced_points;
    if (w.inflation_point) item["inflation_point"] = *w.inflation_point;
    if (!w.inflation_curve.empty()) {
      Ordered curve = Ordered::array();
      for (const auto& [angle, weight] : w.inflation_curve) curve.push_back(Ordered::array({angle, weight}));
      item["inflation_curve"] = curve;
    }
    wrinkles.push_back(item);
  }
  Ordered mesh{{"path", rig.mesh_path}};
  if (!rig.mesh_name.empty()) mesh["name"] = rig.mesh_name;
  if (!rig.up_axis.empty()) mesh["up_axis"] = rig.up_axis;
  Ordered root{{"format", kFormat}, {"version", kVersion}, {"mesh", mesh}};
  if (!rig.units.empty()) root["units"] = rig.units;
  if (rig.left) root["hand"] = "left";
  root["dffd"] = dffd_settings_json(rig.dffd);
  root["control_points"] = points;
  root["skeleton"] = Ordered{{"joints", joints_json(rig.skeleton)}};
  root["wrinkles"] = wrinkles;
  if (rig.pose) root["pose"] = pose_json(*rig.pose);
  return json_text(root);
}

void save_rig(const std::string& path, const Rig& rig, SaveIo& io) { save_with_backup(path, text_to_save(path, [&] { return rig_text(rig); }), io); }

}  // namespace handrig
