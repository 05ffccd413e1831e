// The Pose panel in the real window: its Mirror button (index's pose mirrored onto middle, one undo
// step) and its library (one click poses the hand as the pose file says, one undo step). The panel's widgets are found where the editor's own panels put them: the same panels run
// headless in this process (a Dear ImGui context of the window's size and style, no drawing), the
// mouse moved over the Properties column until ImGui reports the widget wanted as hovered; each
// click goes to both, so the headless panels follow the window (headers opened, combos chosen).
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <filesystem>
#include <optional>

#include "rig/pose_file.h"
#include "rig/rig_file.h"
#include "support/temp_dir.h"
#include "ui/panel_layout.h"
#include "ui/panel_scratch.h"
#include "ui/panels.h"
#include "ui/workspace.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

constexpr int kWidth = 1024, kHeight = 768;

/// The editor's panels headless: the main menu and the Properties panel, as EditorWindow lays them.
class ShadowPanels {
 public:
  explicit ShadowPanels(const std::string& rig) : workspace_(ui::Workspace::open(rig)) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = {static_cast<float>(kWidth), static_cast<float>(kHeight)};
    // As ImGuiSession styles it at content scale 1 (Xvfb).
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 3, style.FrameRounding = 2, style.WindowBorderSize = 0;
    ImFontConfig font;
    font.SizePixels = 13;
    io.Fonts->AddFontDefault(&font);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    scratch_.pose_folder = std::string(HANDRIG_SOURCE_DIR) + "/assets/poses";  // as `handrig` sets it (the bundled one)
    for (int k = 0; k < 3; ++k) frame({-1, -1}, false);
  }
  ~ShadowPanels() { ImGui::DestroyContext(); }

  /// One frame with the mouse at `at`, its left button `down`; returns the hovered item's ID.
  ImGuiID frame(ImVec2 at, bool down) {
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 60;
    io.MousePos = at;
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    ui::Actions actions;
    const float menu = ui::main_menu(workspace_, actions);
    const ui::PanelLayout layout = ui::layout_panels(io.DisplaySize.x, io.DisplaySize.y, menu, 1, workspace_.panel_sizes);
    ui::properties_panel(workspace_.state(), layout.properties, scratch_, actions);
    properties_ = layout.properties;
    const ImGuiID hovered = ImGui::GetCurrentContext()->HoveredId;
    ImGui::EndFrame();
    return hovered;
  }
  /// A click at `at` (press, release), as the window gets it.
  void click(ImVec2 at) {
    frame(at, false);
    frame(at, true);
    frame(at, false);
    frame({-1, -1}, false);
  }
  /// The centre of the item `id` in window `window`, searched over the Properties column.
  std::optional<ImVec2> find(const char* window, const char* id) {
    for (float y = properties_.y + 2; y < properties_.y + properties_.height; y += 3)
      for (float x = properties_.x + 4; x < properties_.x + properties_.width; x += 6) {
        const ImGuiWindow* w = ImGui::FindWindowByName(window);
        if (!w) return std::nullopt;
        if (frame({x, y}, false) != const_cast<ImGuiWindow*>(w)->GetID(id)) continue;
        // The item's row and columns under the mouse: its centre from the extent hovered.
        float x1 = x;
        while (x1 + 2 < properties_.x + properties_.width && frame({x1 + 2, y}, false) == frame({x, y}, false)) x1 += 2;
        float y1 = y;
        while (frame({x, y1 + 1}, false) == frame({x, y}, false)) y1 += 1;
        frame({-1, -1}, false);
        return ImVec2{(x + x1) / 2, (y + y1) / 2};
      }
    return std::nullopt;
  }
  ui::Workspace& workspace() { return workspace_; }

 private:
  ui::Workspace workspace_;
  ui::PanelScratch scratch_;
  ui::PanelRect properties_{};
};

class PoseMirrorWindow : public testing::TempDirTest {};
class PoseLibraryWindow : public testing::TempDirTest {};

TEST_F(PoseMirrorWindow, MirrorPutsIndexsPoseOnMiddleAbductionTurnedTheOtherWay) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
  const std::string source = std::string(HANDRIG_SOURCE_DIR) + "/assets/";
  std::filesystem::copy_file(source + "hand.obj", dir_ / "hand.obj");
  Rig rig = load_rig(source + "hand.rig.json").rig;
  rig.pose = PoseAngles{{"index_mcp", {{"flex", 30}, {"abduct", 12}}}, {"index_pip", {{"flex", 40}}}};
  const std::string rig_path = path("hand.rig.json");
  save_rig(rig_path, rig);

  EditorProcess editor(rig_path, kWidth, kHeight, path("editor.log"));
  ShadowPanels shadow(rig_path);
  const auto click = [&](const char* window, const char* id) {
    const auto at = shadow.find(window, id);
    ASSERT_TRUE(at) << "no " << id << " in " << window;
    editor.click(static_cast<int>(at->x), static_cast<int>(at->y));
    shadow.click(*at);
    keep_shot(editor.screenshot(), std::string("mirror-after-") + (id[0] == '#' ? id + 2 : id));
  };
  click("Properties", "Pose");  // opens the section
  // From index to middle.
  click("Properties", "to##copy_from");
  click("##Combo_00", "index");
  click("Properties", "##copy_to");
  click("##Combo_00", "middle");
  click("Properties", "Mirror");
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); })) << "Mirror changed nothing";
  const auto before = std::filesystem::last_write_time(rig_path);
  editor.key("ctrl+s");
  ASSERT_TRUE(wait_until([&] { return std::filesystem::last_write_time(rig_path) != before; }));
  const Rig mirrored = load_rig(rig_path).rig;
  ASSERT_TRUE(mirrored.pose);
  EXPECT_DOUBLE_EQ(mirrored.pose->at("middle_mcp").at("flex"), 30);
  EXPECT_DOUBLE_EQ(mirrored.pose->at("middle_pip").at("flex"), 40);
  EXPECT_DOUBLE_EQ(mirrored.pose->at("middle_mcp").at("abduct"), -12) << "abduction is mirrored";
  EXPECT_DOUBLE_EQ(mirrored.pose->at("index_mcp").at("abduct"), 12) << "the source digit keeps its pose";
  // One undo step takes the whole mirror back.
  editor.key("ctrl+z");
  const auto saved = std::filesystem::last_write_time(rig_path);
  editor.key("ctrl+s");
  ASSERT_TRUE(wait_until([&] { return std::filesystem::last_write_time(rig_path) != saved; }));
  const Rig undone = load_rig(rig_path).rig;
  EXPECT_FALSE(undone.pose->count("middle_mcp") && undone.pose->at("middle_mcp").at("abduct") != 0);
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

TEST_F(PoseLibraryWindow, AClickOnFistPosesTheHandAsItsFileSaysAndCtrlZTakesItBack) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs these tests under xvfb-run)";
  const std::string source = std::string(HANDRIG_SOURCE_DIR) + "/assets/";
  std::filesystem::copy_file(source + "hand.obj", dir_ / "hand.obj");
  std::filesystem::copy_file(source + "hand.rig.json", dir_ / "hand.rig.json");
  const std::string rig_path = path("hand.rig.json");

  EditorProcess editor(rig_path, kWidth, kHeight, path("editor.log"));
  ShadowPanels shadow(rig_path);
  const auto click = [&](const char* id) {
    const auto at = shadow.find("Properties", id);
    ASSERT_TRUE(at) << "no " << id << " in Properties";
    editor.click(static_cast<int>(at->x), static_cast<int>(at->y));
    shadow.click(*at);
  };
  const auto save = [&] {
    const auto before = std::filesystem::last_write_time(rig_path);
    editor.key("ctrl+s");
    ASSERT_TRUE(wait_until([&] { return std::filesystem::last_write_time(rig_path) != before; }));
  };
  click("Pose");  // opens the section
  click("fist");
  ASSERT_TRUE(wait_until([&] { return editor.title().ends_with(" *"); })) << "the library's fist changed nothing";
  keep_shot(editor.screenshot(), "library-fist");
  save();
  const Rig posed = load_rig(rig_path).rig;
  const PoseAngles fist = read_pose(source + "poses/fist.pose.json", posed.skeleton);
  ASSERT_TRUE(posed.pose);
  for (const auto& [joint, dofs] : fist)
    for (const auto& [dof, degrees] : dofs) {
      ASSERT_TRUE(posed.pose->count(joint) && posed.pose->at(joint).count(dof)) << joint << "." << dof;
      EXPECT_DOUBLE_EQ(posed.pose->at(joint).at(dof), degrees) << joint << "." << dof;
    }
  // One undo step takes the whole pose back to rest.
  editor.key("ctrl+z");
  save();
  const Rig undone = load_rig(rig_path).rig;
  if (undone.pose) {
    for (const auto& [joint, dofs] : *undone.pose)
      for (const auto& [dof, degrees] : dofs) EXPECT_EQ(degrees, 0) << joint << "." << dof;
  }
  editor.key("ctrl+q");
  EXPECT_EQ(editor.wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
