#pragma once
// Shared by the window tests written after test_editor_window.cpp: a fixture with the finger rig
// copied into the test's folder, the editor started on it, Ctrl+S waited for, screenshots kept
// for people to look at (HANDRIG_UI_SHOTS=FOLDER).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "editor_process.h"
#include "support/rig_fixtures.h"
#include "support/temp_dir.h"

namespace handrig::ui_test {

inline bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

/// Copies `shot` to HANDRIG_UI_SHOTS/NAME.png when that names a folder.
inline void keep_shot(const std::string& shot, const std::string& name) {
  namespace fs = std::filesystem;
  if (const char* folder = std::getenv("HANDRIG_UI_SHOTS"); folder && *folder) {
    fs::create_directories(folder);
    fs::copy_file(shot, fs::path(folder) / (name + ".png"), fs::copy_options::overwrite_existing);
  }
}

class FingerWindowTest : public testing::TempDirTest {
 protected:
  static constexpr int kWidth = 1024, kHeight = 768;

  void SetUp() override {
    TempDirTest::SetUp();
    if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
    for (const char* file : {"finger.rig.json", "finger.obj"})
      std::filesystem::copy_file(testing::kRigData + file, dir_ / file);
    rig_ = path("finger.rig.json");
  }

  std::unique_ptr<EditorProcess> start() { return std::make_unique<EditorProcess>(rig_, kWidth, kHeight, path("editor.log")); }

  /// Ctrl+S and waits until the rig file was rewritten.
  void save(EditorProcess& editor) {
    const auto before = std::filesystem::last_write_time(rig_);
    editor.key("ctrl+s");
    ASSERT_TRUE(wait_until([&] { return std::filesystem::last_write_time(rig_) != before; })) << "Ctrl+S wrote nothing";
  }

  std::string rig_;
};

}  // namespace handrig::ui_test
