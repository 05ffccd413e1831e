#include "rig/inflation_calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "dffd/deformer.h"
#include "mesh/mesh_queries.h"
#include "rig/posing.h"
#include "rig/segment_volume.h"

namespace handrig {
namespace {

double tet(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) { return glm::dot(a, glm::cross(b, c)) / 6.0; }

/// The skin near the calibrated joints, frozen once: the vertices within `reach` bone lengths of
/// any of their centres, and the mesh's extreme vertices, which keep the box (and so the cage) of
/// the whole skin.
struct NearSkin {
  std::vector<int> local;     ///< per mesh vertex: its index in the frozen skin, or -1
  std::vector<int> vertices;  ///< the frozen skin's mesh vertices
  std::unique_ptr<Deformer> deformer;
};

NearSkin freeze_near(const Rig& rig, const Mesh& mesh, const std::vector<int>& joints, const BoneLayout& bones, double reach) {
  NearSkin out;
  out.local.assign(mesh.vertex_count(), -1);
  const auto take = [&](std::size_t v) {
    if (out.local[v] < 0) out.local[v] = static_cast<int>(out.vertices.size()), out.vertices.push_back(static_cast<int>(v));
  };
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    for (const int j : joints) {
      const glm::dvec3 centre = rig.skeleton.joint(j).center;
      if (glm::distance(mesh.positions[v], centre) < reach * glm::distance(bones.tips[j], centre)) {
        take(v);
        break;
      }
    }
  for (int axis = 0; axis < 3; ++axis) {
    const auto [lo, hi] = std::minmax_element(mesh.positions.begin(), mesh.positions.end(),
                                              [&](const glm::dvec3& a, const glm::dvec3& b) { return a[axis] < b[axis]; });
    take(static_cast<std::size_t>(lo - mesh.positions.begin()));
    take(static_cast<std::size_t>(hi - mesh.positions.begin()));
  }
  std::vector<glm::dvec3> rest;
  for (const int v : out.vertices) rest.push_back(mesh.positions[v]);
  std::vector<ControlPoint> controls = rig.control_points();
  for (ControlPoint& c : controls) {
    if (!c.vertex) continue;
    if (out.local[*c.vertex] >= 0) {
      c.vertex = out.local[*c.vertex];
    } else {  // its vertex is carried rigidly here: the point only shapes its neighbours' rows
      c.vertex.reset();
      c.kind = PointKind::Standard;
    }
  }
  out.deformer = std::make_unique<Deformer>(rest, std::move(controls), rig.dffd);
  return out;
}

/// One joint's bends measured on the skin near it (the frozen skin within `reach` of its centre),
/// the rest carried rigidly by its bone.
class JointProbe {
 public:
  JointProbe(const Rig& rig, const PointMotions& motions, const Mesh& mesh, const BoneLayout& bones, const NearSkin& near, int joint,
             double reach)
      : rig_(rig), motions_(motions), mesh_(mesh), bones_(bones), near_skin_(near) {
    const glm::dvec3 centre = rig.skeleton.joint(joint).center;
    const double radius = reach * glm::distance(bones.tips[joint], centre);
    std::vector<bool> mine(mesh.vertex_count(), false);
    for (const int v : near.vertices)
      if (glm::distance(mesh.positions[v], centre) < radius) mine[v] = true, vertices_.push_back(near.local[v]);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& f = mesh.triangles[t];
      (mine[f[0]] || mine[f[1]] || mine[f[2]] ? near_ : far_).push_back(static_cast<int>(t));
    }
    frozen_.resize(near.vertices.size());
  }

  /// Poses `angles` once: the control points, the rigid skin and the far faces' volume.
  void set_pose(const JointAngles& angles) {
    pose_ = pose_control_points(rig_, motions_, angles);
    world_ = forward_kinematics(rig_.skeleton, angles);
    posed_.resize(mesh_.vertex_count());
    for (std::size_t v = 0; v < mesh_.vertex_count(); ++v) {
      const int o = bones_.owner[v];
      posed_[v] = o < 0 ? mesh_.positions[v] : world_[o](mesh_.positions[v]);
    }
    far_volume_ = 0;
    for (const int t : far_) {
      const auto& f = mesh_.triangles[t];
      far_volume_ += tet(posed_[f[0]], posed_[f[1]], posed_[f[2]]);
    }
  }

  ControlPose& pose() { return pose_; }

  /// The skin's volume change from rest (mesh units cubed) and the near faces turned over, for
  /// the pose's control points as they are now.
  std::pair<double, int> measure(double rest_volume) {
    near_skin_.deformer->deform_vertices(pose_, vertices_, frozen_);
    for (const int k : vertices_) posed_[near_skin_.vertices[k]] = frozen_[k];
    double volume = far_volume_;
    int turned = 0;
    const auto& x = mesh_.positions;
    for (const int t : near_) {
      const auto& f = mesh_.triangles[t];
      volume += tet(posed_[f[0]], posed_[f[1]], posed_[f[2]]);
      const int o = bones_.owner[f[0]];
      const glm::dvec3 rest_normal = glm::cross(x[f[1]] - x[f[0]], x[f[2]] - x[f[0]]);
      const glm::dvec3 turned_rest = o < 0 ? rest_normal : world_[o].rotation * rest_normal;
      if (glm::dot(glm::cross(posed_[f[1]] - posed_[f[0]], posed_[f[2]] - posed_[f[0]]), turned_rest) < 0) ++turned;
    }
    return {volume - rest_volume, turned};
  }

 private:
  const Rig& rig_;
  const PointMotions& motions_;
  const Mesh& mesh_;
  const BoneLayout& bones_;
  const NearSkin& near_skin_;
  std::vector<int> vertices_;    ///< this joint's skin: indices into the frozen skin
  std::vector<int> near_, far_;  ///< faces touching this joint's skin, and the others
  std::vector<glm::dvec3> frozen_;
  ControlPose pose_;
  std::vector<Rigid> world_;
  std::vector<glm::dvec3> posed_;
  double far_volume_ = 0;
};

/// One joint's inflation points: rig point index and default weight at the angle being calibrated.
struct Inflation {
  int point;
  double base;
};

}  // namespace

std::vector<CalibratedJoint> calibrate_inflation(Rig& rig, const Mesh& mesh, const BoneLayout& bones,
                                                 const InflationCalibrationOptions& options) {
  std::unordered_map<int, int> index;
  for (std::size_t k = 0; k < rig.points.size(); ++k) index[rig.points[k].id] = static_cast<int>(k);
  const PointMotions motions = assign_point_motions(rig);
  // The joints to calibrate and, per joint, its wrinkles with an inflation curve on its first DOF.
  std::vector<int> joints;
  std::vector<std::vector<int>> joint_wrinkles;
  for (int j = 0; j < static_cast<int>(rig.skeleton.size()); ++j) {
    const Joint& joint = rig.skeleton.joint(j);
    const bool wanted = std::any_of(options.suffixes.begin(), options.suffixes.end(), [&](const std::string& s) { return joint.name.ends_with(s); });
    if (!wanted || joint.dofs.empty() || joint.parent < 0) continue;
    std::vector<int> wrinkles;
    for (std::size_t w = 0; w < rig.wrinkles.size(); ++w) {
      const Wrinkle& wr = rig.wrinkles[w];
      if (wr.joint == joint.name && wr.inflation_point && !wr.inflation_curve.empty() && (!wr.dof || *rig.skeleton.find_dof(j, *wr.dof) == 0))
        wrinkles.push_back(static_cast<int>(w));
    }
    if (!wrinkles.empty()) joints.push_back(j), joint_wrinkles.push_back(std::move(wrinkles));
  }
  std::vector<CalibratedJoint> out;
  if (joints.empty()) return out;
  const NearSkin near = freeze_near(rig, mesh, joints, bones, options.reach);
  const double rest_volume = enclosed_volume(mesh);
  for (std::size_t n = 0; n < joints.size(); ++n) {
    const int j = joints[n];
    const Joint& joint = rig.skeleton.joint(j);
    const std::vector<int>& wrinkles = joint_wrinkles[n];
    const double segments = segments_rest_volume(mesh, bones, {j, joint.parent});
    if (!(segments > 0)) continue;
    std::vector<double> angles;
    for (const double a : options.angles) {
      const double clamped = std::clamp(a, joint.dofs[0].min, joint.dofs[0].max);
      if (clamped > 0 && std::find(angles.begin(), angles.end(), clamped) == angles.end()) angles.push_back(clamped);
    }
    std::sort(angles.begin(), angles.end());
    if (angles.empty()) continue;

    JointProbe probe(rig, motions, mesh, bones, near, j, options.reach);
    CalibratedJoint report{joint.name, {}};
    for (const double a : angles) {
      JointAngles pose = rig.skeleton.rest_angles();
      pose[j][0] = a;
      probe.set_pose(pose);
      std::vector<Inflation> points;
      double rise = 0;
      for (const int w : wrinkles) {
        const double base = evaluate_curve(rig.wrinkles[w].inflation_curve, a);
        points.push_back({index.at(*rig.wrinkles[w].inflation_point), base});
        rise = std::max(rise, base - 1);
      }
      CalibratedAngle c{a, 0, 0, 1, 0, 0};
      const auto eval = [&](double s) {
        for (const Inflation& p : points) probe.pose().weights[p.point] = std::max(1e-3, 1 + s * (p.base - 1));
        const auto [change, turned] = probe.measure(rest_volume);
        return std::pair{change / segments, turned};
      };
      std::tie(c.before, c.turned_before) = eval(1);
      c.after = c.before, c.turned_after = c.turned_before;
      if (rise > 0 && std::abs(c.before) > options.tolerance) {
        double best_s = 1, best = c.before;
        int best_turned = c.turned_before;
        const auto consider = [&](double s, double change, int turned) {
          const bool feasible = turned <= c.turned_before;
          if (feasible && std::abs(change) < std::abs(best)) best_s = s, best = change, best_turned = turned;
          return feasible;
        };
        // The bracket: lo loses volume and is allowed, hi gains (or turns faces over).
        double lo = 1, hi = 1;
        if (c.before < 0) {
          const double top = (options.max_weight - 1) / rise;
          bool closed = false;
          for (double s = 2; lo < top; s = std::min(2 * s, top)) {
            const auto [change, turned] = eval(s);
            if (!consider(s, change, turned) || change >= 0) {
              hi = s, closed = true;
              break;
            }
            lo = s;
          }
          if (!closed) hi = lo;
        } else {
          hi = 1, lo = 0;
          const auto [change, turned] = eval(0);
          consider(0, change, turned);
          if (change > 0) hi = lo = 0;
        }
        for (int step = 0; step < options.steps && hi > lo && std::abs(best) > 0.25 * options.tolerance; ++step) {
          const double s = 0.5 * (lo + hi);
          const auto [change, turned] = eval(s);
          if (!consider(s, change, turned) || change >= 0)
            hi = s;
          else
            lo = s;
        }
        c.factor = best_s, c.after = best, c.turned_after = best_turned;
      }
      for (const Inflation& p : points) probe.pose().weights[p.point] = p.base;
      report.angles.push_back(c);
    }
    // The curves through the calibrated knots, keeping the default's knots below the first.
    for (const int w : wrinkles) {
      const InflationCurve old = rig.wrinkles[w].inflation_curve;
      InflationCurve curve;
      for (const auto& knot : old)
        if (knot.first < angles.front()) curve.push_back(knot);
      for (const CalibratedAngle& c : report.angles)
        curve.push_back({c.angle, std::max(1e-3, 1 + c.factor * (evaluate_curve(old, c.angle) - 1))});
      rig.wrinkles[w].inflation_curve = curve;
    }
    out.push_back(std::move(report));
  }
  return out;
}

}  // namespace handrig
