// Hostile rig, pose and skeleton files (issue 17): numbers outside the one rule of
// dffd/number_limits.h are refused by the readers (so by validate) with the file and the pointer,
// so that nothing valid fails later in pose; files that are not regular or too large are refused;
// a skeleton the auto-rig cannot use is refused before it can crash it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dffd/error.h"
#include "dffd/finite.h"
#include "mesh/hand_generator.h"
#include "mesh/mesh_io.h"
#include "rig/autorig.h"
#include "rig/hand_skeleton.h"
#include "rig/pose_file.h"
#include "rig/posing.h"
#include "rig/rig_deformer.h"
#include "rig/rig_file.h"
#include "support/rig_fixtures.h"
#include "support/temp_dir.h"

namespace handrig {
namespace {

using ::testing::HasSubstr;
using HostileRigs = testing::TempDirTest;

nlohmann::json finger_rig_json() {
  std::ifstream in(testing::kFingerRig);
  return nlohmann::json::parse(in);
}

/// The message load_rig gives for the finger rig changed by `edit` (written beside its mesh).
std::string rig_error(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json rig = finger_rig_json();
  edit(rig);
  const std::string path = testing::kRigData + "hostile_" + std::to_string(::getpid()) + ".rig.json";
  std::ofstream(path) << rig.dump(1);
  std::string message = "<no InputError thrown>";
  try {
    load_rig(path);
  } catch (const InputError& e) {
    message = e.what();
  }
  std::filesystem::remove(path);
  const std::string prefix = path + ": ";
  EXPECT_THAT(message, ::testing::StartsWith(prefix));
  return message.substr(std::min(message.size(), prefix.size()));
}

TEST(HostileRigNumbers, AreRefusedWithTheirPointer) {
  EXPECT_THAT(rig_error([](auto& r) { r["control_points"][0]["position"][1] = 1e300; }),
              HasSubstr("/control_points/0/position/1: number 1e+300 is beyond the limit of 1e12"));
  EXPECT_THAT(rig_error([](auto& r) { r["control_points"][2]["weight"] = 1e308; }),
              HasSubstr("/control_points/2/weight: number 1e+308 is beyond the limit"));
  EXPECT_THAT(rig_error([](auto& r) { r["control_points"][2]["weight"] = 1e-300; }),
              HasSubstr("/control_points/2/weight: weight must be at least 1e-12"));
  EXPECT_THAT(rig_error([](auto& r) { r["skeleton"]["joints"][1]["center"][0] = 1.7e308; }),
              HasSubstr("/skeleton/joints/1/center/0: number 1.7e+308 is beyond the limit"));
  EXPECT_THAT(rig_error([](auto& r) { r["skeleton"]["joints"][0]["dofs"][0]["axis"] = {1e308, 1e308, 0}; }),
              HasSubstr("/skeleton/joints/0/dofs/0/axis/0: number 1e+308 is beyond the limit"));
}

TEST(HostileRigNumbers, WhatTheRuleAllowsPosesToFiniteSkin) {
  // The largest joint centre and weight the readers take: posing gives finite positions.
  nlohmann::json rig = finger_rig_json();
  rig["skeleton"]["joints"][1]["center"] = {0, 1e12, 0};
  for (auto& p : rig["control_points"]) p["weight"] = 1e12;
  const std::string path = testing::kRigData + "limit_" + std::to_string(::getpid()) + ".rig.json";
  std::ofstream(path) << rig.dump(1);
  const LoadedRig loaded = load_rig(path);
  std::filesystem::remove(path);
  const RigDeformer deformer(loaded.rig, loaded.mesh.positions, 1);
  PoseAngles pose;
  pose["pip"]["flex"] = 90;
  const std::vector<glm::dvec3> skin = deformer.pose(resolve_pose(loaded.rig.skeleton, pose, "test").angles);
  for (const glm::dvec3& x : skin) ASSERT_TRUE(is_finite(x));
}

TEST_F(HostileRigs, PoseFileErrorsShowBytesEscaped) {
  const Rig rig = read_rig(testing::kFingerRig);
  const std::string file = write_text("binary.json", std::string("\x7f" "ELF\x01\x02", 6));
  try {
    read_pose(file, rig.skeleton);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_THAT(message, HasSubstr("binary.json"));
    EXPECT_THAT(message, HasSubstr("\\x7f"));
    EXPECT_EQ(message.find('\x7f'), std::string::npos) << message;
  }
}

TEST_F(HostileRigs, OnlyRegularFilesOfBoundedSizeAreRead) {
  const std::string zero = path("zero.rig.json");
  std::filesystem::create_symlink("/dev/zero", zero);
  EXPECT_THAT([&] { read_rig(zero); }, ::testing::ThrowsMessage<InputError>(HasSubstr("zero.rig.json: is a device")));
  const std::string fifo = path("fifo.rig.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT([&] { read_rig(fifo); }, ::testing::ThrowsMessage<InputError>(HasSubstr("fifo.rig.json: is a FIFO")));
  const std::string big = path("big.rig.json");
  std::ofstream(big) << "{";
  std::filesystem::resize_file(big, (std::size_t{256} << 20) + 1);  // sparse: takes no disk
  EXPECT_THAT([&] { read_rig(big); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("big.rig.json: is 256 MiB, more than the 256 MiB handrig reads")));
  EXPECT_THAT([&] { read_rig(path("")); }, ::testing::ThrowsMessage<InputError>(HasSubstr("is a folder")));
}

TEST_F(HostileRigs, ANameThatIsNotUtf8IsRefusedNamingTheFile) {
  Rig rig = read_rig(testing::kFingerRig);
  rig.mesh_path = "caf\xe9/finger.obj";
  const std::string file = path("latin1.rig.json");
  EXPECT_THAT([&] { save_rig(file, rig); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("latin1.rig.json: cannot be saved: the text \"caf?/finger.obj\" is not valid UTF-8")));
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(HostileSkeletons, AJointFarOutsideTheMeshIsRefusedBeforeTheAutoRig) {
  const Mesh mesh = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  std::vector<HandJoint> joints = default_hand_joints();
  for (const double far : {1e308, -1e308, 1e12}) {
    Skeleton skeleton = hand_skeleton(joints);
    skeleton.set_center(*skeleton.find("ring_pip"), {0, far, 0});
    EXPECT_THAT([&] { autorig(mesh, skeleton, "hand.obj"); },
                ::testing::ThrowsMessage<InputError>(HasSubstr("joint ring_pip is centred far outside the mesh")));
  }
}

TEST(HostileSkeletons, AMissingJointIsNamed) {
  const Mesh mesh = read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj");
  std::vector<HandJoint> joints = default_hand_joints();
  std::vector<Joint> kept;
  const Skeleton full = hand_skeleton(joints);
  for (const Joint& j : full.joints())
    if (j.name != "ring_pip") kept.push_back(j);
  for (Joint& j : kept) {
    if (j.parent >= 0) {
      const std::string parent = full.joint(j.parent).name;
      j.parent = -1;
      for (std::size_t k = 0; k < kept.size(); ++k)
        if (kept[k].name == parent) j.parent = static_cast<int>(k);
    }
  }
  const Skeleton broken(std::move(kept));
  EXPECT_THAT([&] { autorig(mesh, broken, "hand.obj"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("the skeleton has no joint ring_pip")));
}

}  // namespace
}  // namespace handrig
