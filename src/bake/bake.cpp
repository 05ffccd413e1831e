#include "bake/bake.h"

#include <Eigen/Dense>
#include <algorithm>

#include "bake/correctives.h"
#include "bake/sample_poses.h"
#include "bake/skin_fit.h"
#include "dffd/box3.h"
#include "dffd/error.h"
#include "rig/bone_layout.h"
#include "rig/linear_blend_skinning.h"

namespace handrig {
namespace {

void report(const BakeOptions& o, double fraction, const std::string& what) {
  if (o.progress) o.progress(fraction, what);
}

BakedSkin distance_skin(std::span<const glm::dvec3> rest, const Skeleton& skeleton) {
  const SkinWeights w = distance_skin_weights(rest, skeleton, bone_layout(rest, skeleton));
  BakedSkin out;
  out.weights.influences = 4;
  for (std::size_t v = 0; v < rest.size(); ++v)
    for (int k = 0; k < 4; ++k) {
      out.weights.joints.push_back(w.joints[v][k]);
      out.weights.weights.push_back(w.weights[v][k]);
    }
  return out;
}

/// Rest-space residual: (sum_k w_k R_k)^-1 (target - lbs).
glm::dvec3 to_rest(const BakedWeights& w, std::size_t v, const std::vector<Rigid>& world, const glm::dvec3& r) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (int k = 0; k < w.influences; ++k) {
    const double wk = w.weights[v * w.influences + k];
    const int j = w.joints[v * w.influences + k];
    if (wk == 0) continue;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    if (j >= 0)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) R(a, b) = world[j].rotation[b][a];
    M += wk * R;
  }
  const Eigen::Vector3d x = M.partialPivLu().solve(Eigen::Vector3d(r.x, r.y, r.z));
  return {x(0), x(1), x(2)};
}

}  // namespace

std::vector<SkinError> measure_skin_errors(const RigDeformer& rig, std::span<const glm::dvec3> rest,
                                           const std::vector<std::pair<const BakedSkin*, bool>>& skins,
                                           const std::vector<JointAngles>& poses) {
  std::vector<SkinError> e(skins.size());
  std::vector<double> sum(skins.size(), 0.0);
  std::vector<glm::dvec3> lbs(rest.size()), target(rest.size());
  for (const JointAngles& pose : poses) {
    rig.pose(pose, target);
    for (std::size_t k = 0; k < skins.size(); ++k) {
      evaluate_baked_skin(*skins[k].first, rest, rig.rig().skeleton, pose, skins[k].second, lbs);
      for (std::size_t v = 0; v < rest.size(); ++v) {
        const double d = distance(lbs[v], target[v]);
        sum[k] += d;
        e[k].worst = std::max(e[k].worst, d);
      }
    }
  }
  const double count = static_cast<double>(poses.size() * rest.size());
  for (std::size_t k = 0; k < skins.size(); ++k) e[k].mean = count > 0 ? sum[k] / count : 0;
  return e;
}

SkinError measure_skin_error(const RigDeformer& rig, std::span<const glm::dvec3> rest, const BakedSkin& skin,
                             bool with_correctives, const std::vector<JointAngles>& poses) {
  return measure_skin_errors(rig, rest, {{&skin, with_correctives}}, poses).front();
}

BakeResult bake_rig(const RigDeformer& rig, std::span<const glm::dvec3> rest, const BakeOptions& options) {
  if (options.influences < 1) throw InputError("influences must be at least 1");
  if (options.correctives < 0) throw InputError("the number of correctives must not be negative");
  const Skeleton& skeleton = rig.rig().skeleton;
  Box3 box;
  for (const glm::dvec3& x : rest) box.extend(x);
  BakeResult out;
  out.report.hand_size = box.diagonal();

  const std::vector<JointAngles> poses = sample_poses(skeleton, options.random_samples, options.seed);
  const std::size_t S = poses.size(), V = rest.size();
  out.report.sample_poses = static_cast<int>(S);
  std::vector<float> stored(S * V * 3);
  SkinFit fit(rest, candidate_joints(rig), out.report.hand_size);
  std::vector<glm::dvec3> target(V);
  for (std::size_t s = 0; s < S; ++s) {
    if (s % 16 == 0) report(options, 0.5 * s / S, "fitting skin weights");
    rig.pose(poses[s], target);
    fit.add_pose(forward_kinematics(skeleton, poses[s]), target);
    for (std::size_t v = 0; v < V; ++v)
      for (int a = 0; a < 3; ++a) stored[(s * V + v) * 3 + a] = static_cast<float>(target[v][a]);
  }
  out.skin.weights = fit.solve(options.influences);

  report(options, 0.5, "fitting correctives");
  if (options.correctives > 0) {
    std::vector<glm::dvec3> lbs(V);
    for (std::size_t s = 0; s < S; ++s) {
      const std::vector<Rigid> world = forward_kinematics(skeleton, poses[s]);
      evaluate_baked_skin(out.skin, rest, skeleton, poses[s], false, lbs);
      for (std::size_t v = 0; v < V; ++v) {
        float* r = &stored[(s * V + v) * 3];
        const glm::dvec3 y{r[0], r[1], r[2]};
        const glm::dvec3 d = to_rest(out.skin.weights, v, world, y - lbs[v]);
        for (int a = 0; a < 3; ++a) r[a] = static_cast<float>(d[a]);
      }
    }
    CorrectiveFitInput in;
    in.skeleton = &skeleton;
    in.weights = &out.skin.weights;
    in.poses = &poses;
    in.residuals = &stored;
    in.vertex_count = V;
    in.count = options.correctives;
    out.skin.correctives = fit_correctives(in);
  }
  stored = {};

  report(options, 0.7, "measuring the error on held-out poses");
  const std::vector<JointAngles> held = random_poses(skeleton, options.held_out, options.seed + 1);
  out.report.held_out_poses = static_cast<int>(held.size());
  std::optional<BakedSkin> distance;
  try {
    distance = distance_skin(rest, skeleton);
  } catch (const InputError&) {
    // the skeleton's bones do not fit this skin: no baseline
  }
  std::vector<std::pair<const BakedSkin*, bool>> skins{{&out.skin, false}, {&out.skin, true}};
  if (distance) skins.push_back({&*distance, false});
  const std::vector<SkinError> errors = measure_skin_errors(rig, rest, skins, held);
  out.report.fitted = errors[0];
  out.report.corrected = errors[1];
  if (distance) out.report.distance = errors[2];
  report(options, 1.0, "baked");
  return out;
}

}  // namespace handrig
