// The editor window as a user drives it: the real `handrig` under Xvfb (ctest runs this binary
// under xvfb-run), real X input through xdotool, the saved rig read back, screenshots compared.
// Pixel positions come from the editor's own framing (window_geometry.h), in the back view
// (number key 2): the finger stands upright, the mcp joint below the pip joint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "dffd/box3.h"
#include "editor_process.h"
#include "render/image.h"
#include "rig/rig_file.h"
#include "support/rig_fixtures.h"
#include "support/temp_dir.h"
#include "window_geometry.h"

namespace handrig::ui_test {
namespace {
namespace fs = std::filesystem;

constexpr int kWidth = 1024, kHeight = 768;

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

/// The mean absolute difference of the RGB values of two same-sized images over rows [y0, y1)
/// and columns [x0, x1).
double mean_difference(const render::Image& a, const render::Image& b, int x0, int y0, int x1, int y1) {
  double sum = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const auto p = a.at(x, y), q = b.at(x, y);
      for (int c = 0; c < 3; ++c) sum += std::abs(p[c] - q[c]);
    }
  return sum / (3.0 * (x1 - x0) * (y1 - y0));
}

/// Keeps the screenshot for people to look at when HANDRIG_UI_SHOTS names a folder.
void keep(const std::string& shot, const std::string& name) {
  if (const char* folder = std::getenv("HANDRIG_UI_SHOTS"); folder && *folder) {
    fs::create_directories(folder);
    fs::copy_file(shot, fs::path(folder) / (name + ".png"), fs::copy_options::overwrite_existing);
  }
}

class EditorWindowTest : public testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
    for (const char* file : {"finger.rig.json", "finger.obj"}) fs::copy_file(testing::kRigData + file, dir_ / file);
    rig_ = path("finger.rig.json");
  }

  std::unique_ptr<EditorProcess> start() { return std::make_unique<EditorProcess>(rig_, kWidth, kHeight, path("editor.log")); }

  /// Ctrl+S and waits until the rig file was rewritten (its .bak appears or its bytes change).
  void save(EditorProcess& editor) {
    const auto before = fs::last_write_time(rig_);
    editor.key("ctrl+s");
    ASSERT_TRUE(wait_until([&] { return fs::last_write_time(rig_) != before; })) << "Ctrl+S wrote nothing";
  }

  std::string rig_;
};

TEST_F(EditorWindowTest, StartsWithTheRigsNameInTheTitleAndQuitsWithZeroWhenNothingIsUnsaved) {
  auto editor = start();
  EXPECT_EQ(editor->title(), "handrig \xE2\x80\x94 finger.rig.json");
  keep(editor->screenshot(), "start");
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
  EXPECT_FALSE(fs::exists(rig_ + ".bak")) << "quitting saved nothing";
}

TEST_F(EditorWindowTest, WithoutArgumentsOpensTheBundledHand) {
  const std::string bundled = std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json";
  if (!fs::exists(bundled)) GTEST_SKIP() << "no bundled rig yet: " << bundled;
  EditorProcess editor(bundled, kWidth, kHeight, path("editor.log"), false);
  EXPECT_EQ(editor.title(), "handrig \xE2\x80\x94 hand.rig.json");
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(std::chrono::seconds(60)), 0);
}

TEST_F(EditorWindowTest, PlaceClickOnTheBundledHandAddsOneControlPoint) {
  const fs::path assets = fs::path(HANDRIG_SOURCE_DIR) / "assets";
  if (!fs::exists(assets / "hand.rig.json")) GTEST_SKIP() << "no bundled rig yet";
  for (const char* file : {"hand.rig.json", "hand.obj"}) fs::copy_file(assets / file, dir_ / file);
  const std::string rig = path("hand.rig.json");
  const LoadedRig before = load_rig(rig);
  const WindowGeometry geometry(rig, kWidth, kHeight, view::NamedView::back);
  // The skin point facing the camera (largest z) nearest the middle of the hand's box.
  const auto& skin = geometry.workspace().state().skin();
  const Box3 box = view::bounds_of(skin);
  std::size_t best = 0;
  double best_score = -1e300;
  for (std::size_t v = 0; v < skin.size(); ++v) {
    const double score = skin[v].z - 4 * std::hypot(skin[v].x - box.center().x, skin[v].y - box.center().y) / box.diagonal();
    if (score > best_score) best = v, best_score = score;
  }
  const auto at = geometry.of(skin[best]);
  EditorProcess editor(rig, kWidth, kHeight, path("editor.log"));
  editor.key("2");
  editor.key("p");
  editor.click(at.x, at.y);
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); }, std::chrono::seconds(60))) << "the click changed nothing";
  keep(editor.screenshot(), "hand-placed");
  const auto saved_before = fs::last_write_time(rig);
  editor.key("ctrl+s");
  ASSERT_TRUE(wait_until([&] { return fs::last_write_time(rig) != saved_before; }, std::chrono::seconds(60)));
  const LoadedRig after = load_rig(rig);  // validates too
  ASSERT_EQ(after.rig.points.size(), before.rig.points.size() + 1);
  EXPECT_LT(glm::distance(after.rig.points.back().position, skin[best]), 0.05 * box.diagonal()) << "not where the click was";
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(std::chrono::seconds(60)), 0);
}

TEST_F(EditorWindowTest, PoseDragOnTheBundledHandMovesThatFingerAndNothingFarFromIt) {
  const fs::path assets = fs::path(HANDRIG_SOURCE_DIR) / "assets";
  if (!fs::exists(assets / "hand.rig.json")) GTEST_SKIP() << "no bundled rig yet";
  for (const char* file : {"hand.rig.json", "hand.obj"}) fs::copy_file(assets / file, dir_ / file);
  const std::string rig = path("hand.rig.json");
  const WindowGeometry geometry(rig, kWidth, kHeight, view::NamedView::back);
  const auto pip = geometry.joint("index_pip"), dip = geometry.joint("index_dip");
  const auto pinky = geometry.joint("pinky_pip"), thumb = geometry.joint("thumb_ip");
  EditorProcess editor(rig, kWidth, kHeight, path("editor.log"));
  editor.key("2");
  editor.key("r");
  const render::Image before = render::read_png(editor.screenshot());
  editor.drag(pip.x, pip.y, pip.x, pip.y - 80);  // flex 40 degrees
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); }, std::chrono::seconds(60))) << "the drag changed nothing";
  const std::string shot = editor.screenshot();
  keep(shot, "hand-index-bent");
  const render::Image after = render::read_png(shot);
  const auto box = [&](WindowGeometry::Point p, int r) {
    return mean_difference(before, after, std::max(p.x - r, 0), std::max(p.y - r, 0), std::min(p.x + r, kWidth), std::min(p.y + r, kHeight));
  };
  EXPECT_GT(box(dip, 25), 5.0) << "the index finger's tip did not move on screen";
  EXPECT_LT(box(pinky, 25), 0.5) << "the pinky moved";
  EXPECT_LT(box(thumb, 25), 0.5) << "the thumb moved";
  const auto saved_before = fs::last_write_time(rig);
  editor.key("ctrl+s");
  ASSERT_TRUE(wait_until([&] { return fs::last_write_time(rig) != saved_before; }, std::chrono::seconds(60)));
  const Rig posed = load_rig(rig).rig;
  ASSERT_TRUE(posed.pose.has_value());
  EXPECT_NEAR(posed.pose->at("index_pip").at("flex"), 40, 1.0);
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(std::chrono::seconds(60)), 0);
}

TEST_F(EditorWindowTest, PlaceClickOnTheSkinAddsOneControlPointThatCtrlSSaves) {
  const Rig before = load_rig(rig_).rig;
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const auto at = geometry.finger_skin_between_joints();
  auto editor = start();
  editor->key("2");
  editor->key("p");
  editor->click(at.x, at.y);
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); })) << "the click changed nothing: " << editor->title();
  keep(editor->screenshot(), "placed");
  save(*editor);
  EXPECT_TRUE(wait_until([&] { return editor->title() == "handrig \xE2\x80\x94 finger.rig.json"; })) << editor->title();

  const LoadedRig after = load_rig(rig_);  // validates too
  ASSERT_EQ(after.rig.points.size(), before.points.size() + 1);
  const RigPoint& added = after.rig.points.back();
  EXPECT_EQ(added.kind, PointKind::Standard);
  ASSERT_TRUE(added.triangle.has_value());
  EXPECT_NEAR(added.position.y, 3.5, 0.6) << "the point is not where the click was";
  EXPECT_GT(added.position.z, 0.5) << "the point is not on the side facing the back view";
  // It joined the proximal segment's wrinkle, so posing moves it.
  const auto mcp = after.rig.wrinkle_index("mcp");
  ASSERT_TRUE(mcp.has_value());
  const auto& influenced = after.rig.wrinkles[*mcp].influenced_points;
  EXPECT_NE(std::find(influenced.begin(), influenced.end(), added.id), influenced.end());
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(EditorWindowTest, PlaceWithShiftMakesAConstraintPointAndWithCtrlAnInflationPoint) {
  const std::size_t before = load_rig(rig_).rig.points.size();
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const auto at = geometry.finger_skin_between_joints();
  auto editor = start();
  editor->key("2");
  editor->key("p");
  editor->click(at.x, at.y, "shift");
  editor->click(at.x, at.y - 30, "ctrl");
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); }));
  save(*editor);
  const LoadedRig after = load_rig(rig_);
  ASSERT_EQ(after.rig.points.size(), before + 2);
  EXPECT_EQ(after.rig.points[before].kind, PointKind::Constraint);
  EXPECT_TRUE(after.rig.points[before].vertex.has_value());
  EXPECT_EQ(after.rig.points[before + 1].kind, PointKind::Inflation);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(EditorWindowTest, PoseDragOnAJointTurnsItMovesOnlyItsSegmentAndCtrlZUndoesIt) {
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const auto pip = geometry.joint("pip"), mcp = geometry.joint("mcp");
  ASSERT_LT(pip.y, mcp.y) << "the back view shows the finger upright";
  auto editor = start();
  editor->key("2");
  editor->key("r");
  const std::string rest_shot = editor->screenshot();
  keep(rest_shot, "before-posing");
  const render::Image rest = render::read_png(rest_shot);
  editor->drag(pip.x, pip.y, pip.x, pip.y - 100);  // up: flex by 0.5 degree per pixel
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); })) << "the drag changed nothing";
  const std::string bent_shot = editor->screenshot();
  keep(bent_shot, "posed");
  const render::Image bent = render::read_png(bent_shot);
  save(*editor);

  const Rig posed = load_rig(rig_).rig;
  ASSERT_TRUE(posed.pose.has_value());
  EXPECT_NEAR(posed.pose->at("pip").at("flex"), 50, 1.0);
  EXPECT_FALSE(posed.pose->count("mcp")) << "only the dragged joint turned";

  // In the 3D view between the side panels the distal segment (above pip) changed; the skin
  // below mcp did not (the ground grid behind it follows the skin's bounds, so only the skin's
  // own pixels count there).
  const int x0 = kWidth * 27 / 100, x1 = kWidth * 73 / 100;
  EXPECT_GT(mean_difference(rest, bent, x0, 40, x1, pip.y - 25), 4.0);
  const auto base_left = geometry.of({-0.8, 0, 1}), base_right = geometry.of({0.8, 0, 1});
  EXPECT_LT(mean_difference(rest, bent, base_left.x, mcp.y + 40, base_right.x, base_left.y), 0.1);

  editor->key("ctrl+z");
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); }));
  save(*editor);
  const LoadedRig undone = load_rig(rig_);
  EXPECT_FALSE(undone.rig.pose.has_value() && undone.rig.pose->count("pip")) << "Ctrl+Z left the pose";
  const render::Image after_undo = render::read_png(editor->screenshot());
  EXPECT_LT(mean_difference(rest, after_undo, x0, 40, x1, kHeight - 40), 0.5);

  const std::string validate = std::string(HANDRIG_EXE) + " validate " + rig_ + " > " + path("validate.log") + " 2>&1";
  EXPECT_EQ(std::system(validate.c_str()), 0) << "the saved rig does not validate";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(EditorWindowTest, PoseDragWithShiftTurnsTheSecondDofClampedToItsLimits) {
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const auto mcp = geometry.joint("mcp");
  auto editor = start();
  editor->key("2");
  editor->key("r");
  editor->drag(mcp.x, mcp.y, mcp.x, mcp.y - 100, "shift");  // 50 degrees asked, abduct stops at 20
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); })) << "the drag changed nothing";
  keep(editor->screenshot(), "abducted");
  save(*editor);
  const Rig posed = load_rig(rig_).rig;
  ASSERT_TRUE(posed.pose.has_value());
  EXPECT_EQ(posed.pose->at("mcp").at("abduct"), 20);
  EXPECT_FALSE(posed.pose->at("mcp").count("flex")) << "Shift turns the second DOF only";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(EditorWindowTest, CtrlQWithUnsavedChangesAsksFirst) {
  const std::size_t before = load_rig(rig_).rig.points.size();
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const auto at = geometry.finger_skin_between_joints();
  auto editor = start();
  editor->key("2");
  editor->key("p");
  editor->click(at.x, at.y);
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); }));

  editor->key("ctrl+q");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  ASSERT_TRUE(editor->running()) << "quit without asking";
  keep(editor->screenshot(), "asks-before-quitting");
  editor->key("Escape");  // cancel: it keeps running
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_TRUE(editor->running());

  editor->key("ctrl+q");
  editor->key("d");  // don't save
  EXPECT_EQ(editor->wait_exit(), 0);
  EXPECT_EQ(load_rig(rig_).rig.points.size(), before) << "Don't save saved";
}

TEST_F(EditorWindowTest, CtrlQWithUnsavedChangesSavesWhenAskedTo) {
  const std::size_t before = load_rig(rig_).rig.points.size();
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const auto at = geometry.finger_skin_between_joints();
  auto editor = start();
  editor->key("2");
  editor->key("p");
  editor->click(at.x, at.y);
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); }));
  editor->key("ctrl+q");
  editor->key("s");
  EXPECT_EQ(editor->wait_exit(), 0);
  EXPECT_EQ(load_rig(rig_).rig.points.size(), before + 1);
}

TEST_F(EditorWindowTest, SelectToolClickSelectsAPointAndDeleteRemovesIt) {
  const Rig before = load_rig(rig_).rig;
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  // The standard point nearest the camera (largest z), where nothing hides it.
  const RigPoint* front = &before.points[0];
  for (const RigPoint& p : before.points)
    if (p.kind == PointKind::Standard && p.position.z > front->position.z) front = &p;
  const auto at = geometry.of(front->position);
  auto editor = start();
  editor->key("2");
  editor->key("q");
  editor->click(at.x, at.y);
  editor->key("Delete");
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); })) << "nothing was deleted";
  save(*editor);
  const Rig after = load_rig(rig_).rig;
  ASSERT_EQ(after.points.size(), before.points.size() - 1);
  EXPECT_FALSE(after.point_index(front->id).has_value()) << "another point was deleted";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(EditorWindowTest, MoveToolDragsTheSelectedPointInTheViewPlane) {
  const Rig before = load_rig(rig_).rig;
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const RigPoint* front = &before.points[0];
  for (const RigPoint& p : before.points)
    if (p.kind == PointKind::Standard && p.position.z > front->position.z) front = &p;
  const auto at = geometry.of(front->position);
  auto editor = start();
  editor->key("2");
  editor->key("g");
  editor->drag(at.x, at.y, at.x + 40, at.y);  // a press on an unselected point selects it first
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); })) << "nothing moved";
  save(*editor);
  const Rig after = load_rig(rig_).rig;
  ASSERT_EQ(after.points.size(), before.points.size());
  const RigPoint& moved = after.points[*after.point_index(front->id)];
  // The back view's image plane is the xy plane: it moved right, at the same height and depth,
  // and lands under the cursor.
  EXPECT_GT(moved.position.x - front->position.x, 0.1);
  EXPECT_NEAR(moved.position.y, front->position.y, 1e-6);
  EXPECT_NEAR(moved.position.z, front->position.z, 1e-6);
  EXPECT_NEAR(geometry.of(moved.position).x, at.x + 40, 1.5);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

/// The Wrinkle tool: I (influenced step), Ctrl+click a point of the pip line selects wrinkle pip,
/// a click on a point in no wrinkle puts it in pip's influenced set; L (line step) and a click on
/// another appends it to pip's line; two Ctrl+Z give the rig back as it was.
TEST_F(EditorWindowTest, WrinkleToolPutsClickedPointsIntoTheSelectedWrinkle) {
  const Rig before = load_rig(rig_).rig;
  const WindowGeometry geometry(rig_, kWidth, kHeight, view::NamedView::back);
  const Wrinkle& pip = before.wrinkles[*before.wrinkle_index("pip")];
  // Points nearest the camera (largest z), where nothing hides them: one of pip's line, two in no wrinkle.
  const auto in_any_wrinkle = [&](int id) {
    for (const Wrinkle& w : before.wrinkles)
      if (std::count(w.wrinkle_points.begin(), w.wrinkle_points.end(), id) ||
          std::count(w.influenced_points.begin(), w.influenced_points.end(), id) || w.inflation_point == id)
        return true;
    return false;
  };
  std::vector<const RigPoint*> free, line;
  for (const RigPoint& p : before.points) {
    if (std::count(pip.wrinkle_points.begin(), pip.wrinkle_points.end(), p.id)) line.push_back(&p);
    else if (p.kind == PointKind::Standard && !in_any_wrinkle(p.id)) free.push_back(&p);
  }
  const auto nearest_first = [](const RigPoint* a, const RigPoint* b) { return a->position.z > b->position.z; };
  std::sort(free.begin(), free.end(), nearest_first);
  std::sort(line.begin(), line.end(), nearest_first);
  ASSERT_GE(free.size(), 2u);
  ASSERT_FALSE(line.empty());
  // Two free points at least 30 pixels apart, so each click finds its own.
  const RigPoint* second = nullptr;
  for (const RigPoint* p : free) {
    const auto a = geometry.of(free[0]->position), b = geometry.of(p->position);
    if (std::hypot(a.x - b.x, a.y - b.y) > 30) {
      second = p;
      break;
    }
  }
  ASSERT_NE(second, nullptr);

  auto editor = start();
  editor->key("2");
  editor->key("i");
  const auto on_line = geometry.of(line[0]->position);
  editor->click(on_line.x, on_line.y, "ctrl");
  const auto a = geometry.of(free[0]->position);
  editor->click(a.x, a.y);
  editor->key("l");
  const auto b = geometry.of(second->position);
  editor->click(b.x, b.y);
  save(*editor);
  const Rig after = load_rig(rig_).rig;
  const Wrinkle& edited = after.wrinkles[*after.wrinkle_index("pip")];
  EXPECT_EQ(edited.influenced_points.back(), free[0]->id);
  EXPECT_EQ(edited.influenced_points.size(), pip.influenced_points.size() + 1);
  EXPECT_EQ(edited.wrinkle_points.back(), second->id);
  EXPECT_EQ(edited.wrinkle_points.size(), pip.wrinkle_points.size() + 1);

  editor->key("ctrl+z");
  editor->key("ctrl+z");
  save(*editor);
  EXPECT_EQ(load_rig(rig_).rig, before);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(EditorWindowTest, SaveAsDialogWritesTheRigUnderTheTypedName) {
  const std::string original = path("finger.rig.json"), copy = path("copy.rig.json");
  const auto before = fs::last_write_time(original);
  auto editor = start();
  editor->key("ctrl+shift+s");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the dialog opens, its name field focused
  editor->type("copy.rig.json");  // replaces the proposed name, which starts selected
  editor->key("Return");
  ASSERT_TRUE(wait_until([&] { return fs::exists(copy); })) << "Save As wrote nothing";
  EXPECT_TRUE(wait_until([&] { return editor->title() == "handrig \xE2\x80\x94 copy.rig.json"; })) << editor->title();
  EXPECT_EQ(load_rig(copy).rig, load_rig(original).rig);
  EXPECT_EQ(fs::last_write_time(original), before);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

/// Ctrl+I imports the bundled hand's mesh into a new rig: the default skeleton is fitted and the
/// mesh auto-rigged on the worker thread while the window keeps drawing its progress; the new rig
/// is unsaved, and Ctrl+S asks for a name and writes a rig that validates against its mesh.
TEST_F(EditorWindowTest, ImportingAMeshMakesANewAutoRiggedRigThatSaves) {
  const std::string mesh = std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj";
  const std::string saved = path("imported.rig.json");
  auto editor = start();
  // A dialog's name field takes the keyboard a frame after the dialog opens; under Xvfb a frame
  // of the 26k-vertex hand takes up to a second.
  constexpr auto kDialogOpens = std::chrono::milliseconds(3000);
  editor->key("ctrl+i");
  std::this_thread::sleep_for(kDialogOpens);
  editor->type(mesh);
  editor->key("Return");
  ASSERT_TRUE(wait_until([&] { return editor->title() == "handrig \xE2\x80\x94 untitled *"; }, std::chrono::seconds(60)))
      << "no new rig: " << editor->title();
  editor->key("ctrl+s");  // no path yet: the Save As dialog
  std::this_thread::sleep_for(kDialogOpens);
  editor->type(saved);
  editor->key("Return");
  ASSERT_TRUE(wait_until([&] { return fs::exists(saved); })) << "Save As wrote nothing";
  EXPECT_TRUE(wait_until([&] { return editor->title() == "handrig \xE2\x80\x94 imported.rig.json"; })) << editor->title();
  const LoadedRig loaded = load_rig(saved);
  EXPECT_GT(loaded.rig.points.size(), 1000u);
  EXPECT_GE(loaded.rig.wrinkles.size(), 14u);
  EXPECT_EQ(loaded.mesh.vertex_count(), 26486u);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

TEST_F(EditorWindowTest, ANewerAutosaveIsOfferedAndRecovered) {
  Rig autosaved = load_rig(rig_).rig;
  autosaved.pose = PoseAngles{{"pip", {{"flex", 30.0}}}};
  const std::string autosave = path("finger.rig.autosave.json");
  std::ofstream(autosave, std::ios::binary) << rig_text(autosaved);
  fs::last_write_time(autosave, fs::last_write_time(rig_) + std::chrono::seconds(5));
  auto editor = start();
  keep(editor->screenshot(), "offers-recovery");
  editor->key("r");
  ASSERT_TRUE(wait_until([&] { return editor->title().ends_with(" *"); })) << "recovered nothing: " << editor->title();
  save(*editor);
  const Rig saved = load_rig(rig_).rig;
  ASSERT_TRUE(saved.pose.has_value());
  EXPECT_EQ(saved.pose->at("pip").at("flex"), 30);
  // The editor removes the autosave right after writing the rig.
  EXPECT_TRUE(wait_until([&] { return !fs::exists(autosave); })) << "saving keeps no stale autosave";
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
