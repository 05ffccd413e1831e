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
#include "render/image.h"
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

/// Writes `shown` (a picture read from the window) to HANDRIG_UI_SHOTS/NAME.png when that names a
/// folder.
inline void keep_picture(const render::Image& shown, const std::string& name) {
  namespace fs = std::filesystem;
  if (const char* folder = std::getenv("HANDRIG_UI_SHOTS"); folder && *folder) {
    fs::create_directories(folder);
    render::write_png(shown, (fs::path(folder) / (name + ".png")).string());
  }
}

/// HANDRIG_UI_KEEP_CONFIG (editor_process.cpp) names one settings folder for the editors the
/// test starts, for as long as this lives.
class KeptConfig {
 public:
  explicit KeptConfig(const std::string& folder) { ::setenv("HANDRIG_UI_KEEP_CONFIG", folder.c_str(), 1); }
  ~KeptConfig() { ::unsetenv("HANDRIG_UI_KEEP_CONFIG"); }
};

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

  /// Removes the editor's screenshots from the test's folder: an editor started after another
  /// numbers its shots from 1 again, and would be answered with the first one's pictures.
  void forget_shots() {
    for (const auto& entry : std::filesystem::directory_iterator(dir_))
      if (entry.path().filename().string().starts_with("finger-shot-")) std::filesystem::remove(entry.path());
  }

  std::string rig_;
};

}  // namespace handrig::ui_test
