// Rig, pose and skeleton files (src/rig/rig_file.h, pose_file.h, skeleton_file.h): exact round
// trips, a failed load that changes nothing, and atomic saves that survive a failure at any step.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <fstream>
#include <sstream>

#include "dffd/error.h"
#include "rig/pose_file.h"
#include "rig/rig_file.h"
#include "rig/skeleton_file.h"
#include "support/rig_fixtures.h"
#include "support/temp_dir.h"

namespace handrig {
namespace {

using ::testing::HasSubstr;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RigFile, ReadsTheFingerRig) {
  const LoadedRig loaded = load_rig(testing::kFingerRig);
  const Rig& rig = loaded.rig;
  EXPECT_EQ(loaded.mesh.vertex_count(), 370u);
  EXPECT_EQ(rig.skeleton.size(), 2u);
  EXPECT_EQ(rig.skeleton.joint(1).parent, 0);
  EXPECT_EQ(rig.skeleton.joint(0).dofs.size(), 2u);
  ASSERT_EQ(rig.wrinkles.size(), 2u);
  const Wrinkle& pip = rig.wrinkles[1];
  EXPECT_TRUE(pip.closed);
  EXPECT_EQ(pip.dof, "flex");
  EXPECT_EQ(pip.wrinkle_points.size(), 8u);
  ASSERT_TRUE(pip.inflation_point);
  EXPECT_EQ(rig.points[*rig.point_index(*pip.inflation_point)].kind, PointKind::Inflation);
  EXPECT_EQ(pip.inflation_curve, (InflationCurve{{0, 1}, {90, 4}}));
  EXPECT_FALSE(rig.pose);
}

TEST(RigFile, RoundTripIsExact) {
  const Rig first = read_rig(testing::kFingerRig);
  const std::string text = rig_text(first);
  const Rig second = parse_rig(text, testing::kFingerRig);
  EXPECT_TRUE(second == first);
  EXPECT_EQ(rig_text(second), text);  // writing again gives the same bytes
}

TEST(RigFile, RoundTripKeepsEveryOptionalField) {
  Rig rig = read_rig(testing::kFingerRig);
  rig.pose = PoseAngles{{"mcp", {{"flex", 30.5}, {"abduct", -0.1}}}, {"pip", {{"flex", 1e-7}}}};
  rig.dffd.degree = 1;
  rig.dffd.cage.enabled = false;
  rig.points[0].weight = 0.1 + 0.2;  // not a short decimal: must survive exactly
  rig.points[0].offset = 1.0 / 3.0;
  rig.wrinkles[0].axis_points.reset();
  rig.wrinkles[0].axis_from = "pip";
  rig.skeleton.set_source_name(0, "mixamorig:RightHandIndex1");
  const Rig back = parse_rig(rig_text(rig), testing::kFingerRig);
  EXPECT_TRUE(back == rig);
  EXPECT_EQ(back.skeleton.joint(0).source_name, "mixamorig:RightHandIndex1");
  EXPECT_EQ(back.skeleton.joint(1).source_name, "");
  EXPECT_EQ(back.points[0].weight, 0.1 + 0.2);
  EXPECT_EQ(rig_text(back), rig_text(rig));
}

TEST(RigFile, StartsWithFormatAndVersion) {
  const std::string text = rig_text(read_rig(testing::kFingerRig));
  EXPECT_EQ(text.rfind("{\n  \"format\": \"handrig-rig\",\n  \"version\": \"1.0\",", 0), 0u) << text.substr(0, 80);
}

TEST(RigFile, IgnoresUnknownFieldsAndNewerMinorVersions) {
  std::string text = read_text(testing::kFingerRig);
  text.replace(text.find("\"version\": \"1.0\""), 16, "\"version\": \"1.7\", \"painted_by\": {\"name\": \"x\"}");
  EXPECT_TRUE(parse_rig(text, testing::kFingerRig) == read_rig(testing::kFingerRig));
}

TEST(RigFile, AFailedLoadChangesNothing) {
  LoadedRig current = load_rig(testing::kFingerRig);
  const Rig before = current.rig;
  EXPECT_THROW(current = load_rig(testing::kRigData + "bad/dangling-point.rig.json"), InputError);
  EXPECT_TRUE(current.rig == before);
  EXPECT_EQ(current.mesh.vertex_count(), 370u);
}

TEST(PoseFile, RoundTripAndChecksAgainstTheSkeleton) {
  const Rig rig = read_rig(testing::kFingerRig);
  const PoseAngles pose{{"mcp", {{"flex", 45}, {"abduct", -5.25}}}, {"pip", {{"flex", 90}}}};
  const std::string text = pose_text(pose);
  EXPECT_EQ(parse_pose(text, "p.pose.json", rig.skeleton), pose);
  EXPECT_EQ(pose_text(parse_pose(text, "p.pose.json", rig.skeleton)), text);
  try {
    parse_pose(R"({"format": "handrig-pose", "version": "1.0", "pose": {"pip": {"bend": 3}}})", "p.pose.json", rig.skeleton);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("p.pose.json: /pose/pip/bend: joint pip has no DOF \"bend\""));
  }
}

TEST(SkeletonFile, RoundTripAndChecks) {
  const Skeleton skeleton = read_rig(testing::kFingerRig).skeleton;
  const std::string text = skeleton_text(skeleton);
  EXPECT_TRUE(parse_skeleton(text, "s.json") == skeleton);
  EXPECT_EQ(skeleton_text(parse_skeleton(text, "s.json")), text);
  try {
    parse_skeleton(R"({"format": "handrig-skeleton", "version": "1.0", "joints": [
      {"name": "a", "parent": "b", "center": [0, 0, 0], "dofs": [{"name": "f", "axis": [1, 0, 0], "min": 0, "max": 1}]},
      {"name": "b", "parent": "a", "center": [0, 1, 0], "dofs": [{"name": "f", "axis": [1, 0, 0], "min": 0, "max": 1}]}]})",
                   "s.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("s.json: /joints/0/parent: the parents of joint a form a cycle"));
  }
}

TEST(SkeletonFile, NormalisesAxes) {
  const Skeleton s = parse_skeleton(R"({"format": "handrig-skeleton", "version": "1.0", "joints": [
      {"name": "a", "parent": null, "center": [0, 0, 0], "dofs": [{"name": "f", "axis": [0, 3, 4], "min": 0, "max": 1}]}]})",
                                    "s.json");
  EXPECT_DOUBLE_EQ(s.joint(0).dofs[0].axis.y, 0.6);
  EXPECT_DOUBLE_EQ(s.joint(0).dofs[0].axis.z, 0.8);
}

/// The real system calls, except that step `fail_at` (counted over the whole save) fails with EIO.
class FailingIo : public SaveIo {
 public:
  enum Step { Create, Write, Fsync, Close, Rename, SyncFolder };
  FailingIo(Step step, int occurrence) : step_(step), occurrence_(occurrence) {}

  int create(const std::string& path) override { return fails(Create) ? -1 : SaveIo::create(path); }
  ssize_t write(int fd, const char* bytes, std::size_t size) override { return fails(Write) ? -1 : SaveIo::write(fd, bytes, size); }
  int fsync(int fd) override { return fails(Fsync) ? -1 : SaveIo::fsync(fd); }
  int close(int fd) override {
    if (fails(Close)) {
      SaveIo::close(fd);
      errno = EIO;
      return -1;
    }
    return SaveIo::close(fd);
  }
  int rename(const std::string& from, const std::string& to) override { return fails(Rename) ? -1 : SaveIo::rename(from, to); }
  int sync_folder(const std::string& folder) override { return fails(SyncFolder) ? -1 : SaveIo::sync_folder(folder); }

 private:
  bool fails(Step step) {
    if (step != step_ || ++seen_ != occurrence_) return false;
    errno = EIO;
    return true;
  }
  Step step_;
  int occurrence_;
  int seen_ = 0;
};

class RigSave : public testing::TempDirTest {};

TEST_F(RigSave, KeepsThePreviousVersionAsBak) {
  Rig rig = read_rig(testing::kFingerRig);
  const std::string file = path("hand.rig.json");
  save_rig(file, rig);
  EXPECT_FALSE(std::filesystem::exists(backup_path(file)));
  const std::string first = read_text(file);
  rig.points[0].weight = 2;
  save_rig(file, rig);
  EXPECT_EQ(read_text(backup_path(file)), first);
  EXPECT_EQ(read_text(file), rig_text(rig));
  // No temporary file is left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path(""))) ++files;
  EXPECT_EQ(files, 2);
}

struct Failure {
  FailingIo::Step step;
  int occurrence;  ///< 1: while writing the .bak, 2: while writing the rig itself
  const char* says;
};

class RigSaveFailure : public testing::TempDirTest, public ::testing::WithParamInterface<Failure> {};

TEST_P(RigSaveFailure, LeavesTheOldFileAndBakIntactAndSaysWhatFailed) {
  const Failure f = GetParam();
  Rig rig = read_rig(testing::kFingerRig);
  const std::string path = this->path("hand.rig.json");
  save_rig(path, rig);  // version 1
  rig.points[0].weight = 2;
  save_rig(path, rig);  // version 2; .bak holds version 1
  const std::string old_file = read_text(path);
  const std::string old_bak = read_text(backup_path(path));
  rig.points[0].weight = 3;
  FailingIo io(f.step, f.occurrence);
  std::string message;
  try {
    save_rig(path, rig, io);
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_THAT(message, HasSubstr(f.says));
  if (f.step == FailingIo::SyncFolder && f.occurrence == 2) {
    // The rename happened: the new content is in place, and the message says it may not be durable.
    EXPECT_EQ(read_text(path), rig_text(rig));
    EXPECT_THAT(message, HasSubstr("a crash now could still lose the change"));
    return;
  }
  EXPECT_EQ(read_text(path), old_file);
  const std::string bak = read_text(backup_path(path));
  EXPECT_TRUE(bak == old_bak || bak == old_file) << "the .bak is neither its old self nor the old file";
  if (f.occurrence == 1) {
    EXPECT_THAT(message, HasSubstr("hand.rig.json is unchanged"));
    // Up to its rename the .bak is untouched; after it, the .bak holds the old file.
    EXPECT_EQ(bak, f.step == FailingIo::SyncFolder ? old_file : old_bak);
    if (f.step != FailingIo::SyncFolder) {
      EXPECT_THAT(message, HasSubstr("hand.rig.json.bak: cannot be written"));
    }
  }
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path.substr(0, path.rfind('/')))) ++files;
  EXPECT_EQ(files, 2) << "a temporary file was left behind";
}

std::string failure_name(const ::testing::TestParamInfo<Failure>& info) {
  const char* names[] = {"create", "write", "fsync", "close", "rename", "sync_folder"};
  return std::string(names[info.param.step]) + (info.param.occurrence == 1 ? "_of_bak" : "_of_rig");
}

INSTANTIATE_TEST_SUITE_P(
    EveryStep, RigSaveFailure,
    ::testing::Values(Failure{FailingIo::Create, 1, "creating a temporary file"}, Failure{FailingIo::Write, 1, "writing failed"},
                      Failure{FailingIo::Fsync, 1, "fsync"}, Failure{FailingIo::Close, 1, "closing failed"},
                      Failure{FailingIo::Rename, 1, "renaming"}, Failure{FailingIo::SyncFolder, 1, "flushing its folder"},
                      Failure{FailingIo::Create, 2, "creating a temporary file"}, Failure{FailingIo::Write, 2, "writing failed"},
                      Failure{FailingIo::Fsync, 2, "fsync"}, Failure{FailingIo::Close, 2, "closing failed"},
                      Failure{FailingIo::Rename, 2, "hand.rig.json: cannot be written: renaming"},
                      Failure{FailingIo::SyncFolder, 2, "flushing its folder"}),
    failure_name);

}  // namespace
}  // namespace handrig
