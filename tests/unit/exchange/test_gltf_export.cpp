// The glTF export (src/exchange/gltf_export.h through src/editor/rig_export.h) on the one-finger
// rig, read back with tinygltf and evaluated independently (tests/support/gltf_skin.h): vertex
// order, the skeleton, valid weights, the rest pose, the reported errors reproduced against the
// DFFD, and an animation's frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "bake/bake_json.h"
#include "bake/sample_poses.h"
#include "dffd/box3.h"
#include "dffd/error.h"
#include "editor/rig_export.h"
#include "exchange/gltf_export.h"
#include "rig/posing.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "support/gltf_skin.h"
#include "support/rig_fixtures.h"
#include "support/temp_dir.h"

namespace handrig {
namespace {

constexpr double kScale = 0.01;  // centimetres to metres

class FingerExport : public testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    loaded_ = load_rig(testing::kFingerRig);
    const std::string anim = write_text("bend.json", R"({"format": "handrig-animation", "version": "1.0", "fps": 10,
      "tracks": {"pip.flex": [{"time": 0, "angle": 0}, {"time": 1, "angle": 100, "interpolation": "smooth"}, {"time": 2, "angle": 40}],
                 "mcp.abduct": [{"time": 0, "angle": -15, "interpolation": "step"}, {"time": 1.5, "angle": 10}]}})");
    // All steps: every channel STEP, the morph weights too.
    steps_ = parse_animation(R"({"format": "handrig-animation", "version": "1.0", "fps": 10,
      "tracks": {"pip.flex": [{"time": 0, "angle": 10, "interpolation": "step"}, {"time": 0.73, "angle": 80, "interpolation": "step"},
                              {"time": 1.2, "angle": 30}],
                 "mcp.flex": [{"time": 0.31, "angle": 5, "interpolation": "step"}, {"time": 1.05, "angle": 45}]}})",
                             "steps", &loaded_.rig.skeleton);
    RigExportOptions options;
    options.correctives = 6;
    options.scale = kScale;
    options.animation_files = {anim};
    options.animations = {{"steps", steps_}};
    result_ = export_rig_gltf(loaded_.rig, loaded_.mesh, path("finger.glb"), options);
    skin_ = testing::read_gltf_skin(path("finger.glb"));
    for (const glm::dvec3& x : loaded_.mesh.positions) box_.extend(x);
  }
  const Skeleton& skeleton() const { return loaded_.rig.skeleton; }
  std::vector<std::array<double, 2>> skin_angles(const JointAngles& a) const {
    std::vector<std::array<double, 2>> out{{0, 0}};
    out.insert(out.end(), a.begin(), a.end());
    return out;
  }

  /// The pose of `animation` at `t` as the skin's angles.
  std::vector<std::array<double, 2>> angles_at(const Animation& animation, double t) const {
    return skin_angles(resolve_pose(skeleton(), sample_animation(animation, t), "a").angles);
  }

  LoadedRig loaded_;
  Animation steps_;
  RigExportResult result_;
  testing::GltfSkin skin_;
  Box3 box_;
};

TEST_F(FingerExport, KeepsTheVertexOrderAndTheSkeleton) {
  const std::size_t V = loaded_.mesh.vertex_count();
  ASSERT_GE(skin_.positions.size(), V);
  for (std::size_t v = 0; v < V; ++v)
    EXPECT_LT((skin_.positions[v] / kScale - Eigen::Vector3d(loaded_.mesh.positions[v].x, loaded_.mesh.positions[v].y,
                                                             loaded_.mesh.positions[v].z)).norm(), 1e-6 * box_.diagonal());
  ASSERT_EQ(skin_.joint_names.size(), skeleton().size() + 1);
  EXPECT_EQ(skin_.joint_names[0], "forearm");
  for (std::size_t j = 0; j < skeleton().size(); ++j) EXPECT_EQ(skin_.joint_names[j + 1], skeleton().joint(j).name);
  EXPECT_EQ(skin_.targets.size(), 6u);
  ASSERT_EQ(skin_.model.animations.size(), 2u);  // the file's, then the one given as read
  EXPECT_EQ(skin_.model.animations[0].name, "bend");
  EXPECT_EQ(skin_.model.animations[1].name, "steps");
}

TEST_F(FingerExport, WeightsAreNonNegativeAtMostFourAndSumToOne) {
  EXPECT_EQ(skin_.influences, 4);
  for (const auto& w : skin_.weights) {
    EXPECT_LE(w.size(), 4u);
    double total = 0;
    std::set<int> joints;
    for (const auto& [j, x] : w) {
      EXPECT_GT(x, 0);
      EXPECT_LT(j, static_cast<int>(skin_.joint_names.size()));
      joints.insert(j);
      total += x;
    }
    EXPECT_EQ(joints.size(), w.size());
    EXPECT_NEAR(total, 1, 1e-6);
  }
}

TEST_F(FingerExport, RestPoseIsReproduced) {
  const std::vector<Eigen::Vector3d> rest = testing::pose_gltf_skin(skin_, skin_angles(skeleton().rest_angles()));
  for (std::size_t v = 0; v < loaded_.mesh.vertex_count(); ++v) {
    const glm::dvec3& x = loaded_.mesh.positions[v];
    EXPECT_LT((rest[v] / kScale - Eigen::Vector3d(x.x, x.y, x.z)).norm(), 1e-6 * box_.diagonal());
  }
}

TEST_F(FingerExport, IndependentEvaluationReproducesTheReportedErrors) {
  const RigDeformer dffd(loaded_.rig, loaded_.mesh.positions, 1);
  const BakeOptions defaults;
  const std::vector<JointAngles> held = random_poses(skeleton(), defaults.held_out, defaults.seed + 1);
  double sum = 0, worst = 0;
  std::size_t n = 0;
  for (const JointAngles& pose : held) {
    const std::vector<glm::dvec3> target = dffd.pose(pose);
    const std::vector<Eigen::Vector3d> got = testing::pose_gltf_skin(skin_, skin_angles(pose));
    for (std::size_t v = 0; v < target.size(); ++v) {
      const double d = (got[v] / kScale - Eigen::Vector3d(target[v].x, target[v].y, target[v].z)).norm();
      sum += d;
      worst = std::max(worst, d);
      ++n;
    }
  }
  const BakeReport& r = result_.bake.report;
  const double slack = 1e-5 * box_.diagonal();  // the file's floats
  EXPECT_NEAR(sum / n, r.corrected.mean, slack);
  EXPECT_NEAR(worst, r.corrected.worst, slack);
  EXPECT_LT(r.corrected.mean, r.fitted.mean);
}

TEST_F(FingerExport, AnimationSamplesAreTheSampledPoses) {
  const Animation a = read_animation(path("bend.json"), &skeleton());
  const SampledAnimation frames = sample_animation_frames(a, skeleton(), "bend.json");
  for (int k = 0; k <= 20; ++k)  // 2 s at 10 fps, both ends: every frame is a sample
    EXPECT_TRUE(std::any_of(frames.times.begin(), frames.times.end(), [&](double t) { return std::abs(t - k / 10.0) < 1e-9; })) << k;
  ASSERT_EQ(frames.times.size(), 22u);  // and 1 ms before the step key's change at 1.5 s
  EXPECT_NEAR(frames.times[15], 1.499, 1e-12);
  for (std::size_t k = 0; k < frames.times.size(); ++k) {
    const std::vector<Eigen::Vector3d> animated = testing::animated_gltf_skin(skin_, 0, frames.times[k]);
    const std::vector<Eigen::Vector3d> posed = testing::pose_gltf_skin(skin_, skin_angles(frames.poses[k]));
    for (std::size_t v = 0; v < posed.size(); ++v)
      ASSERT_LT((animated[v] - posed[v]).norm() / kScale, 1e-5 * box_.diagonal()) << "time " << frames.times[k] << " vertex " << v;
  }
  EXPECT_DOUBLE_EQ(frames.poses[10][*skeleton().find("pip")][0], 100);
  EXPECT_DOUBLE_EQ(frames.poses[15][*skeleton().find("mcp")][1], -15);  // the step holds until 1.5 s
  EXPECT_DOUBLE_EQ(frames.poses[16][*skeleton().find("mcp")][1], 10);
  // mcp is animated by a step alone: a STEP channel; pip, and the weights with it, LINEAR.
  const tinygltf::Animation& anim = skin_.model.animations.at(0);
  std::map<std::string, std::string> interpolation;
  for (const tinygltf::AnimationChannel& c : anim.channels)
    interpolation[c.target_path == "weights" ? "weights" : skin_.model.nodes[c.target_node].name] = anim.samplers[c.sampler].interpolation;
  EXPECT_EQ(interpolation["mcp"], "STEP");
  EXPECT_EQ(interpolation["pip"], "LINEAR");
  EXPECT_EQ(interpolation["weights"], "LINEAR");
}

TEST_F(FingerExport, AStepAnimationIsExactAtEveryInstantNotOnlyAtFrames) {
  ASSERT_EQ(skin_.model.animations.size(), 2u);
  EXPECT_EQ(skin_.model.animations[1].name, "steps");
  for (const tinygltf::AnimationSampler& sampler : skin_.model.animations[1].samplers) EXPECT_EQ(sampler.interpolation, "STEP");
  // Between frames and next to the keys (0.73 s falls between frames 0.7 and 0.8).
  for (const double t : {0.0, 0.2, 0.3099, 0.3101, 0.72, 0.7299, 0.7301, 0.76, 1.049, 1.051, 1.19, 1.2, 1.5}) {
    const std::vector<Eigen::Vector3d> animated = testing::animated_gltf_skin(skin_, 1, t);
    const std::vector<Eigen::Vector3d> posed = testing::pose_gltf_skin(skin_, angles_at(steps_, t));
    for (std::size_t v = 0; v < posed.size(); ++v)
      ASSERT_LT((animated[v] - posed[v]).norm() / kScale, 1e-5 * box_.diagonal()) << "time " << t << " vertex " << v;
  }
}

TEST_F(FingerExport, ATableOverTwoJointsReadsBackFromTheFile) {
  BakedSkin skin = result_.bake.skin;
  ASSERT_FALSE(skin.correctives.empty());
  CorrectiveDriver d;  // pip's flex with mcp's abduct, 0 at rest
  d.joint = *skeleton().find("pip");
  d.dof = 0;
  d.angles = {0, 55, 110};
  d.joint2 = *skeleton().find("mcp");
  d.dof2 = 1;
  d.angles2 = {-20, 0, 20};
  d.values = {0.2, 0, -0.1, 0.3, 0.1, -0.2, 0.5, 0.4, 0.6};
  skin.correctives[0].drivers.push_back(d);
  GltfExport scene;
  scene.mesh = &loaded_.mesh;
  scene.skeleton = &skeleton();
  scene.scale = kScale;
  scene.weights = {skin.weights.influences, skin.weights.joints, skin.weights.weights};
  const std::vector<std::string> names = corrective_names(skin, skeleton());
  for (std::size_t t = 0; t < skin.correctives.size(); ++t)
    scene.targets.push_back({names[t], skin.correctives[t].vertices, skin.correctives[t].deltas});
  scene.node_extras_json = corrective_extras_json(skin, skeleton());
  EXPECT_NE(scene.node_extras_json.find(R"("joint":"pip","dof":"flex","angles":[0.0,55.0,110.0],"joint2":"mcp","dof2":"abduct")"),
            std::string::npos);
  write_gltf(path("two.glb"), scene);
  const testing::GltfSkin file = testing::read_gltf_skin(path("two.glb"));
  std::vector<glm::dvec3> ours(loaded_.mesh.vertex_count());
  for (const JointAngles& pose : random_poses(skeleton(), 6, 7)) {
    evaluate_baked_skin(skin, loaded_.mesh.positions, skeleton(), pose, true, ours);
    const std::vector<Eigen::Vector3d> theirs = testing::pose_gltf_skin(file, skin_angles(pose));
    for (std::size_t v = 0; v < ours.size(); ++v)
      ASSERT_LT((theirs[v] / kScale - Eigen::Vector3d(ours[v].x, ours[v].y, ours[v].z)).norm(), 1e-5 * box_.diagonal()) << v;
    EXPECT_NE(corrective_weight(skin.correctives[0], pose), corrective_weight(result_.bake.skin.correctives[0], pose));  // it counts
  }
}

TEST_F(FingerExport, JointsCarryTheSourceFilesNames) {
  Rig rig = loaded_.rig;
  rig.skeleton.set_source_name(*rig.skeleton.find("pip"), "mixamorig:RightHandIndex2");
  RigExportOptions options;
  options.correctives = 2;
  options.scale = kScale;
  export_rig_gltf(rig, loaded_.mesh, path("named.glb"), options);
  const testing::GltfSkin file = testing::read_gltf_skin(path("named.glb"));
  const auto at = std::find(file.node_names.begin(), file.node_names.end(), "mixamorig:RightHandIndex2");
  ASSERT_NE(at, file.node_names.end());
  EXPECT_EQ(file.joint_names[at - file.node_names.begin()], "pip") << "the extras map the node back to handrig's joint";
  EXPECT_NE(std::find(file.node_names.begin(), file.node_names.end(), "mcp"), file.node_names.end()) << "no source name: handrig's";
}

TEST_F(FingerExport, SplitsOnlyWhereAPositionHasSeveralUvOrNormalPairs) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.triangles = {{0, 1, 2}, {2, 1, 3}};
  m.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.5}};
  m.uv_triangles = {{0, 1, 2}, {4, 1, 3}};  // vertex 2 has two uvs
  const GltfVertexSplit split = split_gltf_vertices(m);
  ASSERT_EQ(split.source.size(), 5u);
  EXPECT_EQ(split.source[4], 2);
  EXPECT_EQ(split.corner_vertex, (std::vector<int>{0, 1, 2, 4, 1, 3}));
}

TEST_F(FingerExport, RefusesAnotherExtension) {
  GltfExport scene;
  scene.mesh = &loaded_.mesh;
  EXPECT_THROW(write_gltf(path("finger.obj"), scene), InputError);
}

}  // namespace
}  // namespace handrig
