// Fix 5 of issue 19 in the real window, read from its pixels (screen_text.h): the Morphology
// section names each finger's length in full ("finger_length.index", ...), where beside its slider the
// Properties column cut all five finger lengths to "finger_length".
#include <gtest/gtest.h>

#include "render/image.h"
#include "rig/morphology.h"
#include "screen_text.h"
#include "shadow_panels.h"
#include "window_status.h"
#include "window_test.h"

namespace handrig::ui_test {
namespace {

class LabelsWindow : public FingerWindowTest {};

TEST_F(LabelsWindow, MorphologyNamesEveryFingersLengthInFull) {
  auto editor = start();
  ShadowPanels shadow(rig_, kWidth, kHeight);
  const auto header = shadow.find("Properties", "Morphology");
  ASSERT_TRUE(header) << "no Morphology header in Properties";
  editor->click(static_cast<int>(header->x), static_cast<int>(header->y));
  shadow.click(*header);
  const ui::PanelRect& p = shadow.layout().properties;
  const PixelRegion column{static_cast<int>(p.x), static_cast<int>(p.y), static_cast<int>(p.x + p.width),
                           static_cast<int>(p.y + p.height)};
  const ScreenText text;
  std::vector<std::string> names;  // the five the column cut (those below them may need a scroll)
  for (const std::string& name : morph_parameter_names())
    if (name.starts_with("finger_length.")) names.push_back(name);
  ASSERT_EQ(names.size(), 5u);
  render::Image shown;
  // The section opens on the editor's next frame.
  const bool all = wait_until([&] {
    shown = shown_window();
    for (const std::string& name : names)
      if (!text.find(shown, name, column)) return false;
    return true;
  });
  if (const char* folder = std::getenv("HANDRIG_UI_SHOTS"); folder && *folder) {
    std::filesystem::create_directories(folder);
    render::write_png(shown, std::string(folder) + "/morphology-names.png");
  }
  for (const std::string& name : names) EXPECT_TRUE(text.find(shown, name, column)) << name << " is not shown in full";
  EXPECT_TRUE(all);
  editor->key("ctrl+q");
  EXPECT_EQ(editor->wait_exit(), 0);
}

}  // namespace
}  // namespace handrig::ui_test
