#include "bench/hand_scene.h"

#include <tbb/parallel_for.h>

#include <limits>
#include <map>
#include <memory>
#include <mutex>

#include "mesh/hand_generator.h"
#include "mesh/normals.h"
#include "rig/bone_layout.h"
#include "rig/rig_file.h"

namespace handrig::bench {
namespace {

int nearest_vertex(const std::vector<glm::dvec3>& vertices, const glm::dvec3& p) {
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const glm::dvec3 d = vertices[v] - p;
    const double d2 = glm::dot(d, d);
    if (d2 < best_d2) best_d2 = d2, best = static_cast<int>(v);
  }
  return best;
}

// Flexes every finger's mcp, pip and dip joint and the thumb's joints: a loose fist, within limits.
JointAngles fist(const Skeleton& skeleton) {
  JointAngles angles = skeleton.rest_angles();
  const std::map<std::string, double> flex{{"_mcp", 45}, {"_pip", 60}, {"_dip", 30}, {"_ip", 30}};
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const Joint& joint = skeleton.joint(static_cast<int>(j));
    for (const auto& [suffix, degrees] : flex)
      if (joint.name.ends_with(suffix)) angles[j][0] = std::clamp(degrees, joint.dofs[0].min, joint.dofs[0].max);
  }
  return angles;
}

// The poses, bones and probe of a scene whose mesh and rig are set.
void finish(HandScene& s) {
  const std::vector<glm::dvec3>& V = s.mesh.positions;
  glm::dvec3 lo = V[0], hi = V[0];
  for (const glm::dvec3& p : V) lo = glm::min(lo, p), hi = glm::max(hi, p);
  s.size = glm::distance(lo, hi);

  s.angles = fist(s.rig.skeleton);
  const JointAngles& angles = s.angles;
  const PointMotions motions = assign_point_motions(s.rig);
  s.pose = pose_control_points(s.rig, motions, angles);
  s.rest_pose = pose_control_points(s.rig, motions, s.rig.skeleton.rest_angles());
  JointAngles drag = s.rig.skeleton.rest_angles();
  drag[*s.rig.skeleton.find("index_pip")][0] = 60;
  s.one_joint = pose_control_points(s.rig, motions, drag);
  const std::vector<Rigid> world = forward_kinematics(s.rig.skeleton, angles);
  for (const BoneSegment& b : bone_layout(V, s.rig.skeleton).segments) {
    s.bones.push_back({b.a, b.b});
    s.bone_pose.push_back(to_mat34({world[b.joint].rotation, world[b.joint].translation}));
  }
  // The probe: at the skin nearest the middle of the index finger's middle phalanx, 0.2% of the
  // hand's size out.
  const auto pip = s.rig.skeleton.find("index_pip"), dip = s.rig.skeleton.find("index_dip");
  const glm::dvec3 target = (s.rig.skeleton.joint(*pip).center + s.rig.skeleton.joint(*dip).center) * 0.5;
  const int v = nearest_vertex(V, target);
  const std::vector<glm::dvec3> normals = vertex_normals(V, s.mesh.triangles);
  s.probe = {V[v] + normals[v] * (0.002 * s.size), PointKind::Standard, 1.0, std::nullopt};
}

HandScene build(int resolution) {
  HandScene s;
  s.resolution = resolution;
  s.mesh = make_hand({.resolution = resolution}).mesh;
  s.rig = read_rig(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json");
  const std::vector<glm::dvec3>& V = s.mesh.positions;
  std::vector<RigPoint*> bound;
  for (RigPoint& p : s.rig.points)
    if (p.vertex) bound.push_back(&p);
  tbb::parallel_for(std::size_t(0), bound.size(), [&](std::size_t i) {
    const int v = nearest_vertex(V, bound[i]->position);
    bound[i]->vertex = v;
    bound[i]->position = V[v];
    bound[i]->triangle.reset(), bound[i]->offset.reset();
  });
  finish(s);
  return s;
}

}  // namespace

const HandScene& hand_scene(int resolution) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<HandScene>> scenes;
  std::lock_guard<std::mutex> lock(mutex);
  auto& s = scenes[resolution];
  if (!s) s = std::make_unique<HandScene>(build(resolution));
  return *s;
}

const HandScene& rig_file_scene(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<HandScene>> scenes;
  std::lock_guard<std::mutex> lock(mutex);
  auto& s = scenes[path];
  if (!s) {
    LoadedRig loaded = load_rig(path);
    s = std::make_unique<HandScene>();
    s->resolution = -1;
    s->mesh = std::move(loaded.mesh);
    s->rig = std::move(loaded.rig);
    finish(*s);
  }
  return *s;
}

std::size_t hand_vertices(int resolution) { return hand_scene(resolution).mesh.vertex_count(); }

}  // namespace handrig::bench
