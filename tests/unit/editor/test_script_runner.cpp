// The script runner in-process (src/editor/script_runner.h): words and comments, the first failing
// line stops with its number, usage messages, screenshots through the renderer it is given.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "dffd/error.h"
#include "editor/pose_library.h"
#include "editor/script_runner.h"
#include "editor/script_words.h"
#include "editor_fixture.h"
#include "rig/pose_file.h"
#include "support/temp_dir.h"

namespace handrig::editor {
namespace {

using ::testing::HasSubstr;
using testing::finger_editor;

std::string error_of(Editor& editor, const std::string& script, std::ostream& out) {
  ScriptRunner runner(editor, out, "/scripts", nullptr);
  try {
    runner.run(script, "s.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScriptWords, SplitsQuotesAndComments) {
  EXPECT_EQ(split_script_line("  save \"a b.json\"  # the end"), (std::vector<std::string>{"save", "a b.json"}));
  EXPECT_EQ(split_script_line("# all comment"), std::vector<std::string>{});
  EXPECT_EQ(split_script_line("pose a#b 3"), (std::vector<std::string>{"pose", "a#b", "3"}));
  EXPECT_THROW(split_script_line("save \"open"), InputError);
}

TEST(ScriptRunner, RunsLinesSkipsCommentsAndStopsAtTheFirstFailure) {
  Editor editor = finger_editor();
  std::ostringstream out;
  const std::string error = error_of(editor,
                                     "# a comment\n"
                                     "\n"
                                     "pose pip.flex 30\n"
                                     "pose pip.flex 500\n"
                                     "wrinkle axis pip 169 161\n"
                                     "pose mcp.flex 10\n",
                                     out);
  EXPECT_EQ(error, "s.txt:5: axis point 169 is not on the line of wrinkle pip");
  EXPECT_EQ(out.str(), "pip.flex: 500 clamped to 110 (its limit)\n");
  EXPECT_EQ((*editor.state().rig().pose).at("pip").at("flex"), 110);
  EXPECT_FALSE(editor.state().rig().pose->count("mcp"));  // line 6 never ran
}

TEST(ScriptRunner, NumbersFollowTheOneRuleAndSaveNeedsAName) {
  const auto script_error = [](const std::string& script) {
    Editor editor = finger_editor();
    std::ostringstream out;
    return error_of(editor, script, out);
  };
  EXPECT_THAT(script_error("joint center pip 0 -1e308 0\n"), HasSubstr("s.txt:1: \"-1e308\" is out of range"));
  EXPECT_THAT(script_error("joint center pip 0 1e13 0\n"), HasSubstr("s.txt:1: \"1e13\" is out of range"));
  EXPECT_THAT(script_error("save \"\"\n"), HasSubstr("s.txt:1: save needs a file name"));
  // A denormal is a number: the script stops at the next line, not at it.
  EXPECT_THAT(script_error("joint center pip 4.9e-324 5 0\nnonsense\n"), HasSubstr("s.txt:2: unknown command"));
}

TEST(ScriptRunner, UsageAndUnknownCommands) {
  std::ostringstream out;
  Editor editor = finger_editor();
  EXPECT_EQ(error_of(editor, "spwan standard\n", out), "s.txt:1: unknown command \"spwan\" (see README, Scripting)");
  EXPECT_EQ(error_of(editor, "pick 10\n", out), "s.txt:1: usage: pick X Y");
  EXPECT_EQ(error_of(editor, "\npick 10 ten\n", out), "s.txt:2: \"ten\" is not a number; usage: pick X Y");
  EXPECT_EQ(error_of(editor, "spawn standard\n", out), "s.txt:1: nothing is picked: pick X Y on the skin first");
  EXPECT_EQ(error_of(editor, "size 0x10\n", out), "s.txt:1: the width and height must be positive; usage: size WxH");
  EXPECT_THAT(error_of(editor, "wrinkle frobnicate pip\n", out), HasSubstr("unknown wrinkle command \"frobnicate\""));
  EXPECT_EQ(error_of(editor, "undo\n", out), "s.txt:1: nothing to undo");
}

TEST(ScriptRunner, ScreenshotsNeedARenderer) {
  Editor editor = finger_editor();
  std::ostringstream out;
  EXPECT_EQ(error_of(editor, "screenshot a.png\n", out),
            "s.txt:1: screenshots are not available: this handrig has no renderer for scripts yet");

  struct Recorder : ScreenshotRenderer {
    void render(const EditorState& state, const std::string& path) override {
      paths.push_back(path);
      widths.push_back(state.view.viewport.width);
    }
    std::vector<std::string> paths;
    std::vector<int> widths;
  } recorder;
  ScriptRunner runner(editor, out, "/scripts", &recorder);
  runner.run("size 320x200\nscreenshot shots/a.png\nscreenshot /tmp/b.png\n", "s.txt");
  EXPECT_EQ(recorder.paths, (std::vector<std::string>{"/scripts/shots/a.png", "/tmp/b.png"}));
  EXPECT_EQ(recorder.widths, (std::vector<int>{320, 320}));
}

TEST(ScriptRunner, SelectPrintAndUndo) {
  Editor editor = finger_editor();
  std::ostringstream out;
  ScriptRunner runner(editor, out, "", nullptr);
  runner.run("select 170 171 170\nselect add 172\nselect wrinkle pip\nprint selection\n"
             "weight 2\nundo\nredo\nselect none\nprint selection\n",
             "s.txt");
  EXPECT_EQ(out.str(),
            "selection: points 170 171 172; wrinkle pip; joint none\n"
            "undid set weight\n"
            "redid set weight\n"
            "selection: points none; wrinkle none; joint none\n");
  EXPECT_EQ(editor.state().rig().points[*editor.state().rig().point_index(172)].weight, 2);
}

class ScriptPoseFile : public handrig::testing::TempDirTest {};

/// `pose file PATH` (relative to the script's folder) sets the whole pose as one step; a file
/// naming a joint the rig lacks stops the script with the file's name.
TEST_F(ScriptPoseFile, SetsTheWholePoseAsOneStep) {
  save_pose(path("bent.pose.json"), {{"mcp", {{"flex", 40}}}, {"pip", {{"flex", 75}}}});
  save_pose(path("alien.pose.json"), {{"wrist", {{"flex", 10}}}});
  Editor editor = finger_editor();
  std::ostringstream out;
  ScriptRunner runner(editor, out, path(""), nullptr);
  runner.run("pose pip.flex 10\npose file bent.pose.json\n", "s.txt");
  const PoseAngles expected{{"mcp", {{"flex", 40}}}, {"pip", {{"flex", 75}}}};
  EXPECT_EQ(editor.state().rig().pose, expected);
  runner.run("undo\n", "s.txt");
  EXPECT_EQ(editor.state().rig().pose, (PoseAngles{{"pip", {{"flex", 10}}}}));
  EXPECT_THAT(error_of(editor, "pose file " + path("alien.pose.json") + "\n", out), HasSubstr("alien.pose.json"));
}

TEST(ScriptRunner, SelectInABoxOnTheScreen) {
  Editor editor = finger_editor();
  std::ostringstream out;
  ScriptRunner runner(editor, out, "", nullptr);
  runner.run("size 400x400\nview back\nselect box 0 0 400 400 xray\n", "s.txt");
  EXPECT_EQ(editor.state().selection.points.size(), editor.state().rig().points.size());
  runner.run("select box 0 0 1 1\n", "s.txt");
  EXPECT_TRUE(editor.state().selection.points.empty());
}

TEST(ScriptRunner, PrintSummary) {
  Editor editor = finger_editor();
  std::ostringstream out;
  ScriptRunner runner(editor, out, "", nullptr);
  runner.run("pose pip.flex 45\nselect 170\nprint summary\n", "s.txt");
  const std::string& text = out.str();
  EXPECT_THAT(text, HasSubstr("rig: " + handrig::testing::kFingerRig + " (unsaved changes)\n"));
  EXPECT_THAT(text, HasSubstr("mesh: "));
  EXPECT_THAT(text, HasSubstr(", 370 vertices, 736 triangles\n"));
  EXPECT_THAT(text, HasSubstr("dffd: degree 3, cage box 1.5\n"));
  EXPECT_THAT(text, HasSubstr("control points: 119 (96 standard, 22 constraint, 1 inflation)\n"));
  EXPECT_THAT(text, HasSubstr("joints: mcp (root), pip (parent mcp)\n"));
  EXPECT_THAT(text, HasSubstr("wrinkles: mcp (mcp, 8 closed line, 23 influenced), pip (pip.flex, 8 closed line, 49 influenced, inflation 218)\n"));
  EXPECT_THAT(text, HasSubstr("pose: pip.flex 45\n"));
  EXPECT_THAT(text, HasSubstr("selection: points 170; wrinkle none; joint none\n"));
  EXPECT_THAT(text, HasSubstr("history: 1 undo, 0 redo\n"));
}

TEST(ScriptRunner, PoseCopyAndMirrorOneDigitOntoAnotherAsOneUndoStepEach) {
  Editor editor(open_document(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.rig.json"), {.threads = 1});
  std::ostringstream out;
  ScriptRunner runner(editor, out, "", nullptr);
  runner.run("pose index_mcp.flex 30\npose index_mcp.abduct 12\npose index_pip.flex 50\n", "s.txt");
  const Skeleton& skeleton = editor.state().rig().skeleton;
  const auto angle = [&](const char* joint, int dof) { return editor.state().angles()[*skeleton.find(joint)][dof]; };
  const PoseAngles mirrored = mirrored_digit_pose(skeleton, editor.state().angles(), "index", "middle");
  runner.run_line("pose copy index middle");
  EXPECT_EQ(angle("middle_mcp", 0), 30);
  EXPECT_EQ(angle("middle_mcp", 1), 12);
  EXPECT_EQ(angle("middle_pip", 0), 50);
  runner.run_line("undo");
  runner.run_line("pose mirror index middle");
  EXPECT_EQ(angle("middle_mcp", 1), mirrored.at("middle_mcp").at("abduct"));
  EXPECT_EQ(angle("middle_mcp", 1), -12) << "index and middle abduct about one axis: a mirror turns the other way";
  EXPECT_EQ(angle("middle_pip", 0), 50);
  runner.run_line("undo");
  EXPECT_EQ(angle("middle_mcp", 1), 0) << "one undo step";
  EXPECT_THAT(error_of(editor, "pose mirror index\n", out), HasSubstr("s.txt:1"));
  EXPECT_THAT(error_of(editor, "pose mirror index wrist\n", out), HasSubstr("no joints in common"));
}

}  // namespace
}  // namespace handrig::editor
