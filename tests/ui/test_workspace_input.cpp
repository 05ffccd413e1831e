// The window's model driven without a window (issue 19's fixes): a click's error goes to the
// status line, not a modal; the status tells the truth after a failed open and after orbiting;
// the wheel zooms towards the cursor; auto-rig asks before replacing wrinkles; the window is
// woken when a worker finishes and sees a changed stamp when a dialog opens; F frames the
// selection.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "dffd/error.h"
#include "editor/pose_commands.h"
#include "support/rig_fixtures.h"
#include "ui/framing.h"
#include "ui/redraw_stamp.h"
#include "ui/viewport_controller.h"
#include "ui/workspace.h"
#include "view/projection.h"

namespace handrig::ui {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Not;

Workspace finger_workspace() {
  editor::EditorOptions options;
  options.threads = 1;
  options.viewport = {400, 400};
  Workspace w = Workspace::open(testing::kFingerRig, options);
  w.set_viewport({400, 400});
  return w;
}

InputFrame click_at(view::Pixel at, MouseButton button = MouseButton::left) {
  InputFrame frame;
  InputEvent press{.type = InputEvent::Type::press, .button = button, .position = at};
  InputEvent release = press;
  release.type = InputEvent::Type::release;
  frame.events = {press, release};
  return frame;
}

/// Ticks until long work is done and applied (at most 60 s); what tick() throws propagates.
void finish_work(Workspace& w) {
  for (int k = 0; k < 6000 && w.work().busy(); ++k) {
    w.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

TEST(WorkspaceInput, AClickThatCannotPlaceAPointSaysSoInTheStatusLineNotAModal) {
  Workspace w = finger_workspace();
  w.set_view(view::NamedView::back);
  const editor::EditorState& state = w.state();
  // A constraint point the camera sees: placing another constraint point there is refused.
  std::optional<view::Pixel> at;
  for (std::size_t k = 0; k < state.rig().points.size() && !at; ++k) {
    const RigPoint& p = state.rig().points[k];
    if (p.kind != PointKind::Constraint || !w.editor().point_visible(p.id)) continue;
    const auto s = view::project(state.view.camera, state.view.viewport, state.control_pose().positions[k]);
    if (s && s->pixel.x > 5 && s->pixel.x < 395 && s->pixel.y > 5 && s->pixel.y < 395 && w.editor().pick_skin(s->pixel)) at = s->pixel;
  }
  ASSERT_TRUE(at);
  w.editor().set_tool(editor::Tool::spawn_constraint);
  const std::size_t points = state.rig().points.size();
  ViewportController viewport;
  EXPECT_NO_THROW(viewport.handle(click_at(*at), false, w));
  EXPECT_FALSE(w.dialogs.error) << "a modal opened: " << *w.dialogs.error;
  EXPECT_TRUE(w.status_is_error()) << w.status();
  EXPECT_FALSE(w.status().empty());
  EXPECT_EQ(w.state().rig().points.size(), points);
  EXPECT_FALSE(w.dialogs.modal()) << "the next clicks must reach the viewport";
}

TEST(WorkspaceInput, AFailedOpenSaysItFailed) {
  const std::filesystem::path broken = std::filesystem::temp_directory_path() / "handrig-broken-open.rig.json";
  std::ofstream(broken) << "{ \"format\": ";
  Workspace w = finger_workspace();
  w.open_rig(broken.string());
  EXPECT_THROW(finish_work(w), std::exception);
  EXPECT_THAT(w.status(), HasSubstr("failed"));
  EXPECT_THAT(w.status(), Not(HasSubstr("done")));
  EXPECT_TRUE(w.status_is_error());
  std::filesystem::remove(broken);
}

TEST(WorkspaceInput, OrbitingAwayFromANamedViewReplacesItsName) {
  Workspace w = finger_workspace();
  w.set_view(view::NamedView::three_quarter);
  EXPECT_EQ(w.status(), "three-quarter view");
  InputFrame frame;
  frame.events.push_back({.type = InputEvent::Type::press, .button = MouseButton::middle, .position = {200, 200}});
  frame.events.push_back({.type = InputEvent::Type::move, .position = {260, 210}});
  frame.events.push_back({.type = InputEvent::Type::release, .button = MouseButton::middle, .position = {260, 210}});
  ViewportController viewport;
  viewport.handle(frame, false, w);
  EXPECT_THAT(w.status(), Not(HasSubstr("three-quarter")));
  EXPECT_THAT(w.status(), HasSubstr("yaw"));
}

TEST(WorkspaceInput, TheWheelZoomsTowardsWhatIsUnderTheCursor) {
  Workspace w = finger_workspace();
  w.set_view(view::NamedView::back);
  const editor::EditorState& state = w.state();
  // A pixel off the centre on the skin.
  std::optional<view::Pixel> at;
  for (double x = 120; x < 300 && !at; x += 10)
    for (double y = 60; y < 340 && !at; y += 10)
      if (std::hypot(x - 200, y - 200) > 60 && w.editor().pick_skin({x, y})) at = view::Pixel{x, y};
  ASSERT_TRUE(at);
  const editor::SkinPick pick = *w.editor().pick_skin(*at);
  glm::dvec3 point{};
  for (int k = 0; k < 3; ++k) point = point + state.skin()[state.mesh().triangles[pick.triangle][k]] * pick.barycentric[k];
  const double distance = state.view.camera.distance;
  InputFrame frame;
  frame.events.push_back({.type = InputEvent::Type::scroll, .position = *at, .scroll = 3});
  ViewportController viewport;
  viewport.handle(frame, false, w);
  EXPECT_LT(state.view.camera.distance, distance);
  const auto after = view::project(state.view.camera, state.view.viewport, point);
  ASSERT_TRUE(after);
  EXPECT_NEAR(after->pixel.x, at->x, 0.5);
  EXPECT_NEAR(after->pixel.y, at->y, 0.5);
}

TEST(WorkspaceInput, AutoRigAsksBeforeReplacingTheWrinkles) {
  Workspace w = finger_workspace();
  ASSERT_FALSE(w.state().rig().wrinkles.empty());
  const Rig before = w.state().rig();
  w.autorig();
  ASSERT_TRUE(w.dialogs.confirm);
  EXPECT_THAT(w.dialogs.confirm->question, HasSubstr(std::to_string(before.wrinkles.size()) + " wrinkles"));
  EXPECT_FALSE(w.work().busy());
  EXPECT_TRUE(w.dialogs.modal());
  w.answer_confirmation(false);
  EXPECT_FALSE(w.dialogs.confirm);
  EXPECT_FALSE(w.work().busy());
  EXPECT_TRUE(w.state().rig() == before);
  std::atomic<int> woken{0};
  w.set_wake([&woken] { ++woken; });
  w.autorig();
  w.answer_confirmation(true);
  EXPECT_TRUE(w.work().busy());
  for (int k = 0; k < 6000 && woken == 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(woken, 1) << "the window must be woken when the worker is done";
  // The finger's skeleton is not the default hand's: auto-rig fails, and says so.
  EXPECT_THROW(finish_work(w), InputError);
  EXPECT_THAT(w.status(), HasSubstr("auto-rig failed"));
}

TEST(WorkspaceInput, AutoRigShowsItsOwnStagesInTheProgressWhileItRuns) {
  editor::EditorOptions options;
  options.viewport = {400, 400};
  Workspace w = Workspace::open(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json", options);
  w.autorig();
  w.answer_confirmation(true);  // it replaces the bundled rig's wrinkles
  ASSERT_TRUE(w.work().busy());
  std::vector<WorkProgress::Snapshot> seen;
  for (int k = 0; k < 60000 && w.work().busy(); ++k) {
    const WorkProgress::Snapshot now = w.work().progress();
    if (seen.empty() || now.stage != seen.back().stage) seen.push_back(now);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::vector<std::string> autorig_stages;
  double last = 0;
  for (const WorkProgress::Snapshot& s : seen) {
    EXPECT_GE(s.fraction, last) << s.stage << ": the bar went back";
    last = s.fraction;
    if (s.stage.starts_with("placing control points: ")) {
      autorig_stages.push_back(s.stage);
      EXPECT_GE(s.fraction, 0.1);
      EXPECT_LE(s.fraction, 0.4);
    }
  }
  // Polled, so a short stage may pass unseen; the long ones are seen.
  EXPECT_THAT(autorig_stages, Contains(HasSubstr("spawned points"))) << "the auto-rig's stages were not shown";
  EXPECT_GE(autorig_stages.size(), 3u);
  finish_work(w);
  EXPECT_FALSE(w.work().busy());
  EXPECT_THAT(w.status(), Not(HasSubstr("failed")));
}

TEST(WorkspaceInput, OpeningADialogChangesTheRedrawStamp) {
  Workspace w = finger_workspace();
  const RedrawStamp idle = redraw_stamp(w);
  EXPECT_EQ(redraw_stamp(w), idle) << "nothing changed: the window may wait";
  w.show_file_dialog(FilePurpose::export_posed_obj);
  EXPECT_NE(redraw_stamp(w), idle);
  const RedrawStamp with_dialog = redraw_stamp(w);
  w.dialogs.file.reset();
  EXPECT_NE(redraw_stamp(w), with_dialog);
}

TEST(WorkspaceInput, FrameSelectedAimsAtTheSelectionFromNearer) {
  Workspace w = finger_workspace();
  w.frame_all();
  const double all = w.state().view.camera.distance;
  const RigPoint& p = w.state().rig().points.front();
  w.editor().select_points({p.id});
  w.frame_selected();
  const view::Camera& camera = w.state().view.camera;
  EXPECT_LT(camera.distance, all * 0.6);
  EXPECT_LT(glm::length(camera.target - w.state().control_pose().positions.front()), 1e-9 + 0.2 * all);
  const auto s = view::project(camera, w.state().view.viewport, w.state().control_pose().positions.front());
  ASSERT_TRUE(s);
  EXPECT_GT(s->pixel.x, 0);
  EXPECT_LT(s->pixel.x, 400);
}

}  // namespace
}  // namespace handrig::ui

namespace handrig::ui {
namespace {

TEST(WorkspaceInput, KeysScrubbingAndPlaybackPoseTheHandAndSaveBesideTheRig) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "handrig-timeline-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Workspace w = finger_workspace();
  w.save_as((dir / "f.rig.json").string());
  const int pip = *w.state().rig().skeleton.find("pip");
  w.editor().select_joint("pip");
  w.edit(editor::set_joint_angle("pip", "flex", 0), EditKind::pose);
  w.key_interpolation = Interpolation::Linear;
  w.key_here(false);
  w.animation_time = 1;
  w.edit(editor::set_joint_angle("pip", "flex", 80), EditKind::pose);
  w.key_here(false);
  ASSERT_EQ(w.animation.tracks.size(), 1u);
  w.scrub(0.25);
  w.end_drag();
  EXPECT_DOUBLE_EQ(w.state().angles()[pip][0], 20);
  const std::size_t depth = w.editor().undo_depth();
  w.toggle_play();
  EXPECT_TRUE(w.playing);
  w.advance(0.25);
  EXPECT_DOUBLE_EQ(w.state().angles()[pip][0], 40);
  w.advance(0.6);  // past the end: loops to 0.1 s
  EXPECT_NEAR(w.animation_time, 0.1, 1e-12);
  EXPECT_NEAR(w.state().angles()[pip][0], 8, 1e-9);
  w.looping = false;
  w.advance(5);
  EXPECT_FALSE(w.playing);
  EXPECT_DOUBLE_EQ(w.state().angles()[pip][0], 80);
  EXPECT_EQ(w.editor().undo_depth(), depth + 1) << "the whole playback is one undo step";
  w.save_animation();
  Workspace reopened = Workspace::open((dir / "f.rig.json").string());
  EXPECT_EQ(reopened.animation, w.animation);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace handrig::ui

namespace handrig::ui {
namespace {

TEST(WorkspaceInput, TheRangeOfMotionCheckRunsOnTheWorkerAndKeepsTheWorstSteps) {
  Workspace w = finger_workspace();
  w.check_range_of_motion(4);
  EXPECT_TRUE(w.work().busy());
  finish_work(w);
  ASSERT_FALSE(w.worst_motion.empty());
  EXPECT_LE(w.worst_motion.size(), Workspace::kWorstMotionKept);
  for (std::size_t k = 1; k < w.worst_motion.size(); ++k) EXPECT_GE(w.worst_motion[k - 1].turned_over, w.worst_motion[k].turned_over);
  EXPECT_THAT(w.status(), HasSubstr("range of motion: worst"));
}

}  // namespace
}  // namespace handrig::ui
