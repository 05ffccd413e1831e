#include "editor/script_runner.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dffd/error.h"
#include "editor/joint_commands.h"
#include "editor/point_commands.h"
#include "editor/pose_commands.h"
#include "editor/pose_library.h"
#include "editor/rig_commands.h"
#include "editor/rig_lookup.h"
#include "editor/summary.h"
#include "editor/view_drag.h"
#include "editor/wrinkle_commands.h"
#include "mesh/input_file.h"
#include "rig/pose_file.h"

namespace handrig::editor {

struct ScriptRunner::Entry {
  const char* name;
  const char* usage;
  void (ScriptRunner::*run)(const ScriptArgs&);
};

const ScriptRunner::Entry ScriptRunner::kCommands[] = {
    {"size", "size WxH", &ScriptRunner::size},
    {"view", "view front|back|palm|side|three-quarter", &ScriptRunner::view},
    {"orbit", "orbit DYAW DPITCH", &ScriptRunner::orbit},
    {"tool", "tool select|spawn-standard|spawn-constraint|spawn-inflation|move-points|pose-joint|move-joint", &ScriptRunner::tool},
    {"pick", "pick X Y", &ScriptRunner::pick},
    {"spawn", "spawn standard|constraint|inflation [OFFSET]", &ScriptRunner::spawn},
    {"select", "select ID... | select add ID... | select none | select box X0 Y0 X1 Y1 | select at X Y | select wrinkle NAME | select joint NAME",
     &ScriptRunner::select},
    {"delete", "delete", &ScriptRunner::remove},
    {"move", "move DX DY", &ScriptRunner::move},
    {"kind", "kind standard|constraint|inflation", &ScriptRunner::kind},
    {"weight", "weight W", &ScriptRunner::weight},
    {"wrinkle",
     "wrinkle create NAME JOINT [DOF] | wrinkle add|remove line|influenced NAME | wrinkle axis NAME ID ID | wrinkle axis-from NAME OTHER | "
     "wrinkle inflation NAME ID|none | wrinkle curve NAME ANGLE WEIGHT... | wrinkle closed NAME yes|no | wrinkle delete NAME",
     &ScriptRunner::wrinkle},
    {"joint",
     "joint add NAME PARENT|none X Y Z | joint remove NAME | joint rename NAME NEW | joint parent NAME PARENT|none | "
     "joint center NAME X Y Z",
     &ScriptRunner::joint},
    {"pose", "pose JOINT.DOF DEG | pose rest | pose file PATH | pose copy|mirror FROM_DIGIT TO_DIGIT", &ScriptRunner::pose},
    {"degree", "degree 1|3", &ScriptRunner::degree},
    {"fit-skeleton", "fit-skeleton", &ScriptRunner::fit_skeleton},
    {"autorig", "autorig", &ScriptRunner::autorig},
    {"morph", "morph PARAM=VALUE...", &ScriptRunner::morph},
    {"undo", "undo", &ScriptRunner::undo},
    {"redo", "redo", &ScriptRunner::redo},
    {"save", "save [PATH]", &ScriptRunner::save},
    {"screenshot", "screenshot PATH", &ScriptRunner::screenshot},
    {"print", "print summary|selection", &ScriptRunner::print},
};

namespace {

/// The optional last word of `select box` / `select at`: "xray" takes hidden points too.
bool xray_word(const ScriptArgs& args, std::size_t i) {
  if (args.word(i) != "xray") args.fail("expected \"xray\" or nothing after the pixels, not \"" + args.word(i) + "\"");
  return true;
}

PointKind kind_word(const ScriptArgs& args, std::size_t i) {
  const std::optional<PointKind> kind = point_kind_from_string(args.word(i));
  if (!kind) args.fail("unknown point kind \"" + args.word(i) + "\"");
  return *kind;
}

WrinkleRole role_word(const ScriptArgs& args, std::size_t i) {
  if (args.word(i) == "line") return WrinkleRole::line;
  if (args.word(i) == "influenced") return WrinkleRole::influenced;
  args.fail("\"" + args.word(i) + "\" is neither line nor influenced");
}

std::optional<std::string> parent_word(const ScriptArgs& args, std::size_t i) {
  if (args.word(i) == "none") return std::nullopt;
  return args.word(i);
}

glm::dvec3 vec3_words(const ScriptArgs& args, std::size_t i) { return {args.number(i), args.number(i + 1), args.number(i + 2)}; }

}  // namespace

ScriptRunner::ScriptRunner(Editor& editor, std::ostream& out, std::string folder, ScreenshotRenderer* renderer)
    : editor_(editor), out_(out), folder_(std::move(folder)), renderer_(renderer) {}

void ScriptRunner::note(const std::string& text) {
  if (!text.empty()) out_ << text << "\n";
}

std::string ScriptRunner::resolve(const std::string& path) const {
  const std::filesystem::path p(path);
  return p.is_relative() && !folder_.empty() ? (std::filesystem::path(folder_) / p).string() : path;
}

void ScriptRunner::run_line(const std::string& line) {
  std::vector<std::string> words = split_script_line(line);
  if (words.empty()) return;
  const std::string name = words.front();
  words.erase(words.begin());
  for (const Entry& e : kCommands)
    if (name == e.name) {
      (this->*e.run)(ScriptArgs(std::move(words), e.usage));
      if (const auto autosaved = editor_.tick()) note(*autosaved);
      return;
    }
  throw InputError("unknown command \"" + name + "\" (see README, Scripting)");
}

void ScriptRunner::run(const std::string& text, const std::string& name) {
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    try {
      run_line(line);
    } catch (const InputError& e) {
      throw InputError(name + ":" + std::to_string(number) + ": " + e.what());
    }
  }
}

void ScriptRunner::size(const ScriptArgs& args) {
  args.expect(1);
  const std::string& w = args.word(0);
  const std::size_t x = w.find('x');
  if (x == std::string::npos) args.fail("\"" + w + "\" is not WxH");
  const ScriptArgs parts({w.substr(0, x), w.substr(x + 1)}, "size WxH");
  const int width = parts.integer(0), height = parts.integer(1);
  if (width <= 0 || height <= 0) args.fail("the width and height must be positive");
  editor_.set_viewport({width, height});
}

void ScriptRunner::view(const ScriptArgs& args) {
  args.expect(1);
  const std::optional<view::NamedView> named = view::parse_named_view(args.word(0));
  if (!named) args.fail("unknown view \"" + args.word(0) + "\"");
  editor_.set_view(*named);
}

void ScriptRunner::orbit(const ScriptArgs& args) {
  args.expect(2);
  editor_.orbit(args.number(0), args.number(1));
}

void ScriptRunner::tool(const ScriptArgs& args) {
  args.expect(1);
  const std::optional<Tool> tool = parse_tool(args.word(0));
  if (!tool) args.fail("unknown tool \"" + args.word(0) + "\"");
  editor_.set_tool(*tool);
}

void ScriptRunner::pick(const ScriptArgs& args) {
  args.expect(2);
  editor_.pick({args.number(0), args.number(1)});
}

void ScriptRunner::spawn(const ScriptArgs& args) {
  args.expect(1, 2);
  const PointKind kind = kind_word(args, 0);
  if (!editor_.state().pick) throw InputError("nothing is picked: pick X Y on the skin first");
  const std::optional<double> offset = args.size() == 2 ? std::optional(args.number(1)) : std::nullopt;
  note(editor_.execute(spawn_point(kind, *editor_.state().pick, offset, editor_.options().spawn)));
}

void ScriptRunner::select(const ScriptArgs& args) {
  args.expect(1, SIZE_MAX);
  const std::string& how = args.word(0);
  if (how == "none") {
    args.expect(1);
    editor_.clear_selection();
  } else if (how == "add") {
    args.expect(2, SIZE_MAX);
    editor_.add_to_selection(args.integers(1));
  } else if (how == "box") {
    args.expect(5, 6);
    const bool xray = args.size() == 6 && xray_word(args, 5);
    editor_.select_in_box({args.number(1), args.number(2)}, {args.number(3), args.number(4)}, xray);
  } else if (how == "at") {
    args.expect(3, 4);
    const bool xray = args.size() == 4 && xray_word(args, 3);
    const std::optional<int> id = editor_.point_at({args.number(1), args.number(2)}, xray);
    if (!id) throw InputError("no control point is near pixel (" + args.word(1) + ", " + args.word(2) + ")");
    editor_.select_points({*id});
  } else if (how == "wrinkle") {
    args.expect(2);
    editor_.select_wrinkle(args.word(1));
  } else if (how == "joint") {
    args.expect(2);
    editor_.select_joint(args.word(1));
  } else {
    editor_.select_points(args.integers(0));
  }
}

void ScriptRunner::remove(const ScriptArgs& args) {
  args.expect(0);
  note(editor_.execute(delete_points(editor_.state().selection.points)));
}

void ScriptRunner::move(const ScriptArgs& args) {
  args.expect(2);
  const std::vector<int>& ids = editor_.state().selection.points;
  if (ids.empty()) throw InputError("select control points first: move works on the selected points");
  note(editor_.execute(move_points(dragged_points(editor_.state(), ids, args.number(0), args.number(1)))));
}

void ScriptRunner::kind(const ScriptArgs& args) {
  args.expect(1);
  note(editor_.execute(set_point_kind(editor_.state().selection.points, kind_word(args, 0))));
}

void ScriptRunner::weight(const ScriptArgs& args) {
  args.expect(1);
  note(editor_.execute(set_point_weight(editor_.state().selection.points, args.number(0))));
}

void ScriptRunner::wrinkle(const ScriptArgs& args) {
  args.expect(2, SIZE_MAX);
  const std::string& what = args.word(0);
  const std::vector<int>& selected = editor_.state().selection.points;
  std::unique_ptr<Command> command;
  if (what == "create") {
    args.expect(3, 4);
    command = create_wrinkle(args.word(1), args.word(2), args.size() == 4 ? std::optional(args.word(3)) : std::nullopt, selected);
  } else if (what == "add" || what == "remove") {
    args.expect(3);
    command = what == "add" ? add_to_wrinkle(args.word(2), role_word(args, 1), selected)
                            : remove_from_wrinkle(args.word(2), role_word(args, 1), selected);
  } else if (what == "axis") {
    args.expect(4);
    command = set_axis_points(args.word(1), args.integer(2), args.integer(3));
  } else if (what == "axis-from") {
    args.expect(3);
    command = set_axis_from(args.word(1), args.word(2));
  } else if (what == "inflation") {
    args.expect(3);
    command = set_inflation_point(args.word(1), args.word(2) == "none" ? std::nullopt : std::optional(args.integer(2)));
  } else if (what == "curve") {
    if (args.size() < 4 || args.size() % 2 != 0) args.fail("a curve is pairs of ANGLE WEIGHT");
    InflationCurve curve;
    for (std::size_t i = 2; i < args.size(); i += 2) curve.emplace_back(args.number(i), args.number(i + 1));
    command = set_inflation_curve(args.word(1), curve);
  } else if (what == "closed") {
    args.expect(3);
    if (args.word(2) != "yes" && args.word(2) != "no") args.fail("closed is yes or no");
    command = set_wrinkle_closed(args.word(1), args.word(2) == "yes");
  } else if (what == "delete") {
    args.expect(2);
    command = delete_wrinkle(args.word(1));
  } else {
    args.fail("unknown wrinkle command \"" + what + "\"");
  }
  note(editor_.execute(std::move(command)));
}

void ScriptRunner::joint(const ScriptArgs& args) {
  args.expect(2, SIZE_MAX);
  const std::string& what = args.word(0);
  std::unique_ptr<Command> command;
  if (what == "add") {
    args.expect(6);
    command = add_joint(args.word(1), parent_word(args, 2), vec3_words(args, 3));
  } else if (what == "remove") {
    args.expect(2);
    command = remove_joint(args.word(1));
  } else if (what == "rename") {
    args.expect(3);
    command = rename_joint(args.word(1), args.word(2));
  } else if (what == "parent") {
    args.expect(3);
    command = set_joint_parent(args.word(1), parent_word(args, 2));
  } else if (what == "center") {
    args.expect(5);
    command = move_joint_center(args.word(1), vec3_words(args, 2));
  } else {
    args.fail("unknown joint command \"" + what + "\"");
  }
  note(editor_.execute(std::move(command)));
}

void ScriptRunner::pose(const ScriptArgs& args) {
  args.expect(1, 3);
  if (args.word(0) == "copy" || args.word(0) == "mirror") {
    args.expect(3);
    const bool mirror = args.word(0) == "mirror";
    const std::string &from = args.word(1), &to = args.word(2);
    const Skeleton& skeleton = editor_.state().rig().skeleton;
    const JointAngles& angles = editor_.state().angles();
    PoseAngles pose = mirror ? mirrored_digit_pose(skeleton, angles, from, to) : copied_digit_pose(skeleton, angles, from, to);
    note(editor_.execute(set_pose(std::move(pose), (mirror ? "mirror " : "copy ") + from + " to " + to)));
    return;
  }
  args.expect(1, 2);
  if (args.word(0) == "rest") {
    args.expect(1);
    note(editor_.execute(rest_pose()));
    return;
  }
  args.expect(2);
  if (args.word(0) == "file") {
    note(editor_.execute(set_pose(read_pose(resolve(args.word(1)), editor_.state().rig().skeleton))));
    return;
  }
  const std::string& target = args.word(0);
  const std::size_t dot = target.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == target.size()) args.fail("\"" + target + "\" is not JOINT.DOF");
  note(editor_.execute(set_joint_angle(target.substr(0, dot), target.substr(dot + 1), args.number(1))));
}

void ScriptRunner::degree(const ScriptArgs& args) {
  args.expect(1);
  note(editor_.execute(set_degree(args.integer(0))));
}

void ScriptRunner::fit_skeleton(const ScriptArgs& args) {
  args.expect(0);
  note(editor_.execute(editor::fit_skeleton()));
}

void ScriptRunner::autorig(const ScriptArgs& args) {
  args.expect(0);
  note(editor_.execute(autorig_command()));
}

void ScriptRunner::morph(const ScriptArgs& args) {
  args.expect(1, SIZE_MAX);
  MorphParameters parameters;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& w = args.word(i);
    const std::size_t eq = w.find('=');
    if (eq == std::string::npos || eq == 0) args.fail("\"" + w + "\" is not PARAM=VALUE");
    parameters[w.substr(0, eq)] = ScriptArgs({w.substr(eq + 1)}, "morph PARAM=VALUE...").number(0);
  }
  note(editor_.execute(morph_command(parameters)));
}

void ScriptRunner::undo(const ScriptArgs& args) {
  args.expect(0);
  note("undid " + editor_.undo());
}

void ScriptRunner::redo(const ScriptArgs& args) {
  args.expect(0);
  note("redid " + editor_.redo());
}

void ScriptRunner::save(const ScriptArgs& args) {
  args.expect(0, 1);
  if (args.size() == 0) {
    editor_.save();
  } else {
    if (args.word(0).empty()) args.fail("save needs a file name, got \"\"");
    editor_.save_as(resolve(args.word(0)));
  }
  note("saved " + editor_.state().document().path);
}

void ScriptRunner::screenshot(const ScriptArgs& args) {
  args.expect(1);
  if (!renderer_) throw InputError("screenshots are not available: this handrig has no renderer for scripts yet");
  const std::string path = resolve(args.word(0));
  renderer_->render(editor_.state(), path);
  note("wrote " + path);
}

void ScriptRunner::print(const ScriptArgs& args) {
  args.expect(1);
  if (args.word(0) == "summary")
    out_ << summary_text(editor_);
  else if (args.word(0) == "selection")
    out_ << "selection: " << selection_text(editor_.state().selection) << "\n";
  else
    args.fail("unknown print \"" + args.word(0) + "\"");
}

void run_script_file(Editor& editor, const std::string& path, std::ostream& out, ScreenshotRenderer* renderer) {
  const std::string text = read_input_file(path, kMaxScriptBytes);
  ScriptRunner runner(editor, out, std::filesystem::path(path).parent_path().string(), renderer);
  runner.run(text, path);
}

}  // namespace handrig::editor
