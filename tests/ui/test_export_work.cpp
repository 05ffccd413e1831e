// File > Export for engines (Workspace::export_gltf): the bake runs on the worker with the dialog's
// options, its progress readable meanwhile, and the file and the status line's error come back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <thread>

#include "support/rig_fixtures.h"
#include "ui/workspace.h"

namespace handrig::ui {
namespace {

TEST(ExportWork, BakesOnTheWorkerWithTheDialogsOptions) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("handrig_export_work_" + std::to_string(::getpid()) + ".glb");
  Workspace workspace = Workspace::open(testing::kFingerRig);
  workspace.dialogs.gltf_export.correctives = 3;
  workspace.dialogs.gltf_export.influences = 8;
  workspace.show_file_dialog(FilePurpose::export_gltf);
  ASSERT_TRUE(workspace.dialogs.file);
  EXPECT_EQ(workspace.dialogs.file->name, "finger.glb");
  workspace.choose_file(out.string());
  EXPECT_TRUE(workspace.dialogs.working);
  std::set<std::string> stages;
  for (int k = 0; k < 3000 && workspace.dialogs.working; ++k) {
    stages.insert(workspace.work().progress().stage);
    workspace.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(workspace.dialogs.working) << "the export did not finish";
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_THAT(workspace.status(), ::testing::HasSubstr("with 3 correctives"));
  EXPECT_THAT(workspace.status(), ::testing::HasSubstr("(0 animations)"));  // the timeline has no keys
  EXPECT_GT(stages.size(), 1u) << "the progress never moved";
  std::filesystem::remove(out);
}

TEST(ExportWork, ExportsTheTimelinesKeysAsAnAnimation) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("handrig_export_anim_" + std::to_string(::getpid()) + ".glb");
  Workspace workspace = Workspace::open(testing::kFingerRig);
  workspace.dialogs.gltf_export.correctives = 2;
  workspace.animation.tracks.push_back({"pip", "flex", {{0, 0, Interpolation::Linear}, {0.5, 60, Interpolation::Linear}}});
  workspace.show_file_dialog(FilePurpose::export_gltf);
  ASSERT_TRUE(workspace.dialogs.file);
  workspace.choose_file(out.string());
  for (int k = 0; k < 3000 && workspace.dialogs.working; ++k) {
    workspace.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(workspace.dialogs.working) << "the export did not finish";
  EXPECT_THAT(workspace.status(), ::testing::HasSubstr("(1 animation)"));
  std::ifstream file(out, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("\"animations\":[{"), std::string::npos);  // the glb's JSON chunk
  EXPECT_NE(bytes.find("\"name\":\"finger\""), std::string::npos);
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace handrig::ui
