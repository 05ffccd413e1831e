// The Timeline in the real window (issue 19, keys and playback): keys of the finger's pip.flex set
// at two times with the Timeline's Key button, the hand posed between them linearly or smoothly
// as the interpolation chosen says, playback in real time looping over the keys, a key moved by
// a drag of its diamond and deleted; Ctrl+S writes the keys beside the rig (finger.anim.json).
// The widgets are found where the editor's own panels put them (ShadowPanels, which follows the
// clicks; what is typed into a field it is told directly).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <thread>

#include "editor/pose_commands.h"
#include "rig/animation.h"
#include "rig/rig_file.h"
#include "shadow_item_rect.h"
#include "shadow_panels.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

class TimelineWindow : public FingerWindowTest {
 protected:
  void SetUp() override {
    FingerWindowTest::SetUp();
    if (IsSkipped()) return;
    editor_ = start();
    shadow_ = std::make_unique<ShadowPanels>(rig_, kWidth, kHeight, true);
    animation_ = path("finger.anim.json");
  }

  /// Clicks the widget `id` of ImGui window `window` in the editor and in the shadow.
  void click(const char* window, const char* id) {
    const auto at = shadow_->find(window, id);
    ASSERT_TRUE(at) << "no " << id << " in " << window;
    editor_->click(static_cast<int>(at->x), static_cast<int>(at->y));
    shadow_->click(*at);
  }
  /// The same, the widget of ID `id` (id_in: one inside a tree).
  void click(const char* window, ImGuiID id) {
    const auto at = item_rect(*shadow_, window, id);
    ASSERT_TRUE(at) << "no such item in " << window;
    editor_->click(static_cast<int>(at->centre_x()), static_cast<int>(at->centre_y()));
    shadow_->click({at->centre_x(), at->centre_y()});
  }
  /// Ctrl+click on slider `id` and `value` typed into it (the caller tells the shadow).
  void type_into(const char* window, const char* id, const std::string& value) {
    const auto at = shadow_->find(window, id);
    ASSERT_TRUE(at) << "no " << id << " in " << window;
    editor_->click(static_cast<int>(at->x), static_cast<int>(at->y), "ctrl");
    editor_->type(value);
    editor_->key("Return");
  }
  /// The cursor to `seconds` by typing into the time slider.
  void scrub(double seconds) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", seconds);
    type_into("Timeline", "##time", text);
    shadow_->workspace().scrub(seconds);
    shadow_->workspace().end_drag();
  }
  /// The interpolation combo's item `index` (0 linear, 1 smooth), labelled `name`.
  void choose_interpolation(int index, const char* name) {
    click("Timeline", "##interpolation");
    click("##Combo_00", id_in("##Combo_00", {index, name}));  // ImGui::Combo's PushID(i)
  }
  /// Ctrl+S, waiting for the rig and the keys (written after it); the saved pip.flex.
  double saved_pip() {
    namespace fs = std::filesystem;
    const auto keys_before = fs::exists(animation_) ? fs::last_write_time(animation_) : fs::file_time_type{};
    save(*editor_);
    EXPECT_TRUE(wait_until([&] { return fs::exists(animation_) && fs::last_write_time(animation_) != keys_before; }))
        << "Ctrl+S did not write the keys beside the rig";
    const Rig rig = load_rig(rig_).rig;
    return rig.pose && rig.pose->count("pip") ? rig.pose->at("pip").at("flex") : 0.0;
  }
  Animation saved_animation() const { return read_animation(animation_); }

  std::unique_ptr<EditorProcess> editor_;
  std::unique_ptr<ShadowPanels> shadow_;
  std::string animation_;
};

TEST_F(TimelineWindow, KeysInterpolatePlaybackLoopsInRealTimeKeysMoveAndGo) {
  editor_->key("t");
  shadow_->workspace().timeline_shown = true;
  click("Outliner", id_in("Outliner", {"mcp", "pip"}));  // pip's row is inside mcp's node
  choose_interpolation(0, "linear");
  click("Timeline", "Key");  // pip.flex 0 at 0 s
  scrub(1);
  type_into("Properties", "flex", "80");
  shadow_->workspace().edit(editor::set_joint_angle("pip", "flex", 80), ui::EditKind::pose);
  click("Timeline", "Key");  // pip.flex 80 at 1 s
  scrub(0.25);
  keep_shot(editor_->screenshot(), "timeline-linear-0.25");
  EXPECT_DOUBLE_EQ(saved_pip(), 20) << "linear between 0 at 0 s and 80 at 1 s";
  {
    const Animation a = saved_animation();
    ASSERT_EQ(a.tracks.size(), 1u);
    EXPECT_EQ(a.tracks[0].joint + "." + a.tracks[0].dof, "pip.flex");
    ASSERT_EQ(a.tracks[0].keys.size(), 2u);
    EXPECT_EQ(a.tracks[0].keys[0], (AnimationKey{0, 0, Interpolation::Linear}));
    EXPECT_EQ(a.tracks[0].keys[1], (AnimationKey{1, 80, Interpolation::Linear}));
  }

  // Smooth: the first key re-keyed so; at 0.25 s the ease-in is behind the straight line.
  choose_interpolation(1, "smooth");
  scrub(0);
  click("Timeline", "Key");
  scrub(0.25);
  const double smooth = saved_pip();
  const Animation smoothed = saved_animation();
  ASSERT_EQ(smoothed.tracks.size(), 1u);
  EXPECT_EQ(smoothed.tracks[0].keys[0].interpolation, Interpolation::Smooth);
  EXPECT_NEAR(smooth, sample_track(smoothed.tracks[0], 0.25), 1e-9);
  EXPECT_LT(smooth, 15) << "smooth starts slower than linear (20)";
  EXPECT_GT(smooth, 5);

  // Playback (Space), looping (the default): sampled by saving while it plays.
  choose_interpolation(0, "linear");
  scrub(0);
  click("Timeline", "Key");
  editor_->key("space");
  using Clock = std::chrono::steady_clock;
  struct Sample {
    Clock::time_point at;
    double seconds;  ///< the animation's time, from the saved angle (linear, 80 degrees a second)
  };
  std::vector<Sample> samples;
  const Clock::time_point start = Clock::now();
  while (Clock::now() - start < std::chrono::milliseconds(3500)) samples.push_back({Clock::now(), saved_pip() / 80});
  editor_->key("space");
  keep_shot(editor_->screenshot(), "timeline-paused");
  ASSERT_GE(samples.size(), 4u);
  double advanced = 0;
  int wraps = 0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    double step = samples[k].seconds - samples[k - 1].seconds;
    if (step < 0) step += 1, ++wraps;  // the samples are less than a second apart
    advanced += step;
  }
  const double wall = std::chrono::duration<double>(samples.back().at - samples.front().at).count();
  EXPECT_GE(wraps, 2) << "playback did not loop over the 1 s of keys in " << wall << " s";
  EXPECT_NEAR(advanced, wall, 0.25 * wall + 0.3) << "playback is not in real time";
  const double paused = saved_pip();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // nothing must happen
  EXPECT_EQ(saved_pip(), paused) << "still playing after Space";

  // Without loop, playback stops at the last key.
  click("Timeline", "loop");
  editor_->key("space");
  EXPECT_TRUE(wait_until([&] { return saved_pip() == 80; }, std::chrono::seconds(10))) << "playback did not reach the last key";
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // nothing must happen
  EXPECT_EQ(saved_pip(), 80) << "playback went on past the last key without loop";

  // A drag of the diamond at 1 s to half way along the strip moves that key.
  shadow_->frame({-1, -1}, false);
  const auto strip = item_rect(*shadow_, "Timeline", "##keys");
  ASSERT_TRUE(strip);
  const double length = 1.5;  // the strip shows the keys and half a second more
  const float width = strip->x1 + 1 - strip->x0;
  const auto x_of = [&](double t) { return static_cast<int>(std::lround(strip->x0 + t / length * width)); };
  const int y = static_cast<int>(strip->centre_y());
  editor_->drag(x_of(1), y, x_of(0.5), y);
  saved_pip();
  {
    const Animation a = saved_animation();
    ASSERT_EQ(a.tracks.size(), 1u);
    ASSERT_EQ(a.tracks[0].keys.size(), 2u);
    EXPECT_NEAR(a.tracks[0].keys[1].time, 0.5, 0.02) << "the key at 1 s did not move";
    EXPECT_DOUBLE_EQ(a.tracks[0].keys[1].angle, 80);
    shadow_->workspace().move_keys(1, a.tracks[0].keys[1].time);
  }
  keep_shot(editor_->screenshot(), "timeline-key-moved");

  // A click on the diamond at 0 s goes there; Delete keys takes it away.
  editor_->click(x_of(0), y);
  shadow_->workspace().scrub(0);
  shadow_->workspace().end_drag();
  click("Timeline", "Delete keys");
  saved_pip();
  {
    const Animation a = saved_animation();
    ASSERT_EQ(a.tracks.size(), 1u);
    ASSERT_EQ(a.tracks[0].keys.size(), 1u) << "the key at 0 s was not deleted";
    EXPECT_NEAR(a.tracks[0].keys[0].time, 0.5, 0.02);
  }
  keep_shot(editor_->screenshot(), "timeline-key-deleted");
  editor_->key("ctrl+q");
  EXPECT_EQ(editor_->wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
