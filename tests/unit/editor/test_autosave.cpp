// Saving, the dirty flag, autosave after 60 s of unsaved changes (on an injected clock) and the
// recovery of a newer autosave when a rig is opened again.
#include <gtest/gtest.h>

#include <filesystem>

#include "editor/pose_commands.h"
#include "editor/point_commands.h"
#include "editor_fixture.h"
#include "rig/rig_file.h"
#include "support/temp_dir.h"

namespace handrig::editor {
namespace {

namespace fs = std::filesystem;

class FakeClock : public Clock {
 public:
  double now_seconds() const override { return now; }
  double now = 1000;
};

class Autosave : public handrig::testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    fs::copy_file(handrig::testing::kRigData + "finger.rig.json", path("finger.rig.json"));
    fs::copy_file(handrig::testing::kRigData + "finger.obj", path("finger.obj"));
  }
  Editor open(bool recover = false) {
    EditorOptions options;
    options.threads = 1;
    options.clock = &clock_;
    return Editor(recover ? recover_document(rig()) : open_document(rig()), options, recover);
  }
  std::string rig() const { return path("finger.rig.json"); }
  std::string autosave() const { return path("finger.rig.autosave.json"); }

  FakeClock clock_;
};

TEST(AutosavePath, ReplacesTheJsonSuffix) {
  EXPECT_EQ(autosave_path("/a/hand.rig.json"), "/a/hand.rig.autosave.json");
  EXPECT_EQ(autosave_path("hand.rig"), "hand.rig.autosave.json");
}

TEST_F(Autosave, AfterSixtySecondsOfUnsavedChanges) {
  Editor editor = open();
  EXPECT_FALSE(editor.tick());
  editor.execute(set_joint_angle("pip", "flex", 30));
  clock_.now += 59;
  EXPECT_FALSE(editor.tick());
  EXPECT_FALSE(fs::exists(autosave()));
  clock_.now += 1;
  const auto note = editor.tick();
  ASSERT_TRUE(note);
  EXPECT_EQ(*note, "autosaved to " + autosave());
  // A complete rig that validates, with the editor's content and the same mesh.
  const LoadedRig saved = load_rig(autosave());
  Rig expected = editor.state().rig();
  EXPECT_TRUE(saved.rig == expected);
  EXPECT_TRUE(editor.dirty());  // the rig file itself is still the old one
  // Nothing new: no second write.
  clock_.now += 500;
  EXPECT_FALSE(editor.tick());
  // A new change starts a new 60 s.
  editor.execute(set_joint_angle("pip", "flex", 40));
  clock_.now += 30;
  EXPECT_FALSE(editor.tick());
  clock_.now += 30;
  EXPECT_TRUE(editor.tick());
  EXPECT_TRUE(load_rig(autosave()).rig == editor.state().rig());
}

TEST_F(Autosave, NoneWhenUndoneToTheSavedState) {
  Editor editor = open();
  editor.execute(set_joint_angle("pip", "flex", 30));
  clock_.now += 10;
  editor.undo();
  clock_.now += 100;
  EXPECT_FALSE(editor.tick());
  EXPECT_FALSE(fs::exists(autosave()));
}

TEST_F(Autosave, ANewerAutosaveIsOfferedAndRecovered) {
  EXPECT_FALSE(newer_autosave(rig()));
  Rig changed;
  {
    Editor editor = open();
    editor.execute(spawn_point(PointKind::Standard, {400, {0.3, 0.3, 0.4}}));
    changed = editor.state().rig();
    clock_.now += 61;
    ASSERT_TRUE(editor.tick());
  }  // closed without saving
  fs::last_write_time(autosave(), fs::last_write_time(rig()) + std::chrono::seconds(5));
  EXPECT_EQ(newer_autosave(rig()), autosave());
  Editor recovered = open(true);
  EXPECT_TRUE(recovered.state().rig() == changed);
  EXPECT_EQ(recovered.state().document().path, rig());
  EXPECT_TRUE(recovered.dirty());
  // Saving writes the rig file (keeping the old one as .bak) and removes the autosave.
  recovered.save();
  EXPECT_FALSE(recovered.dirty());
  EXPECT_FALSE(fs::exists(autosave()));
  EXPECT_TRUE(fs::exists(rig() + ".bak"));
  EXPECT_TRUE(load_rig(rig()).rig == changed);
  EXPECT_FALSE(newer_autosave(rig()));
}

TEST_F(Autosave, AnOlderAutosaveIsNotOffered) {
  std::filesystem::copy_file(rig(), autosave());
  fs::last_write_time(autosave(), fs::last_write_time(rig()) - std::chrono::seconds(5));
  EXPECT_FALSE(newer_autosave(rig()));
}

TEST_F(Autosave, SaveAsElsewhereRewritesTheMeshPath) {
  Editor editor = open();
  editor.execute(set_joint_angle("pip", "flex", 20));
  fs::create_directories(path("sub/deeper"));
  editor.save_as(path("sub/deeper/copy.rig.json"));
  EXPECT_FALSE(editor.dirty());
  const LoadedRig copy = load_rig(path("sub/deeper/copy.rig.json"));
  EXPECT_EQ(copy.rig.mesh_path, "../../finger.obj");
  EXPECT_EQ(copy.mesh.vertex_count(), 370u);
  EXPECT_TRUE(copy.rig == editor.state().rig());
  EXPECT_EQ(editor.state().document().path, path("sub/deeper/copy.rig.json"));
}

}  // namespace
}  // namespace handrig::editor
