// `handrig script SCRIPT.txt [RIG.json]`, run as a user runs it: a script that builds a wrinkle
// from picks and saves a rig that validates and poses as it should, the first failing line
// stopping with its number and exit status 1, screenshots, usage, the bundled rig, autosaves.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "mesh/mesh_io.h"
#include "run_handrig.h"

namespace handrig::cli_test {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

const std::string kRig = source_path("tests/data/rigs/finger.rig.json");

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

/// The largest distance a vertex of `a` moved in `b`, over the vertices whose rest y is in [lo, hi).
double largest_motion(const Mesh& a, const Mesh& b, double lo, double hi) {
  double largest = 0;
  for (std::size_t v = 0; v < a.vertex_count(); ++v)
    if (a.positions[v].y >= lo && a.positions[v].y < hi) largest = std::max(largest, glm::distance(a.positions[v], b.positions[v]));
  return largest;
}

TEST(CliScript, BuildsAWrinkleFromPicksAndSavesARigThatValidates) {
  const TempDir dir;
  fs::copy_file(source_path("tests/data/scripts/finger_dip_wrinkle.txt"), dir / "dip.txt");
  const RunResult run = run_handrig({"script", dir / "dip.txt", kRig});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_THAT(run.out, HasSubstr("wrinkle dip at dip.flex: 8 line points"));
  EXPECT_THAT(run.out, HasSubstr("spawned standard point 227, influenced by the selected wrinkle dip"));
  EXPECT_THAT(run.out, HasSubstr("saved " + (dir / "dip.rig.json")));

  const RunResult valid = run_handrig({"validate", dir / "dip.rig.json"});
  ASSERT_EQ(valid.status, 0) << valid.err;
  EXPECT_THAT(valid.out, HasSubstr("valid: 3 joints, 3 wrinkles, 129 control points (98 standard, 30 constraint, 1 inflation)"));

  // Bending dip moves the distal segment and nothing far from the crease (y = 7.5).
  ASSERT_EQ(run_handrig({"pose", dir / "dip.rig.json", "--set", "dip.flex=0", "--out", dir / "rest.obj"}).status, 0);
  ASSERT_EQ(run_handrig({"pose", dir / "dip.rig.json", "--set", "dip.flex=60", "--out", dir / "bent.obj"}).status, 0);
  const Mesh rest = read_mesh(dir / "rest.obj"), bent = read_mesh(dir / "bent.obj");
  EXPECT_EQ(largest_motion(rest, bent, -2, 6), 0);
  EXPECT_GT(largest_motion(rest, bent, 8.5, 10), 1.0);
  for (std::size_t v = 0; v < rest.vertex_count(); ++v) {
    if (rest.positions[v].y > 8.2) {
      EXPECT_GT(glm::distance(rest.positions[v], bent.positions[v]), 0.3) << "vertex " << v;
    }
  }
  // The tip (vertex 369, (0, 9, 0)) turns 60 degrees about the crease towards the palm (-z).
  EXPECT_LT(bent.positions[369].z, -0.8);
}

TEST(CliScript, RebuildsAWrinkleOfTheBundledHandFromPicks) {
  const TempDir dir;
  fs::copy_file(source_path("tests/data/scripts/hand_index_dip_wrinkle.txt"), dir / "dip.txt");
  const RunResult run = run_handrig({"script", dir / "dip.txt", source_path("assets/hand.rig.json")});
  ASSERT_EQ(run.status, 0) << run.err;
  const RunResult valid = run_handrig({"validate", dir / "index_dip.rig.json"});
  ASSERT_EQ(valid.status, 0) << valid.err;
  // The script spawns 8 constraint points on top of the bundled rig's.
  const RunResult bundled = run_handrig({"validate", source_path("assets/hand.rig.json")});
  std::smatch count;
  ASSERT_TRUE(std::regex_search(bundled.out, count, std::regex("20 wrinkles, ([0-9]+) control points"))) << bundled.out;
  EXPECT_THAT(valid.out, HasSubstr("valid: 20 joints, 20 wrinkles, " + std::to_string(std::stoi(count[1]) + 8) + " control points"));

  ASSERT_EQ(run_handrig({"pose", dir / "index_dip.rig.json", "--out", dir / "rest.obj"}).status, 0);
  ASSERT_EQ(run_handrig({"pose", dir / "index_dip.rig.json", "--set", "index_dip.flex=60", "--out", dir / "bent.obj"}).status, 0);
  const Mesh rest = read_mesh(dir / "rest.obj"), bent = read_mesh(dir / "bent.obj");
  const glm::dvec3 dip{-3.41, 15.4, -0.62};  // the index DIP's centre (assets/hand.skeleton.json)
  double segment = 0, far = 0;
  for (std::size_t v = 0; v < rest.vertex_count(); ++v) {
    const double moved = glm::distance(rest.positions[v], bent.positions[v]);
    const double from_dip = glm::distance(rest.positions[v], dip);
    if (from_dip > 4) far = std::max(far, moved);
    if (from_dip < 3 && rest.positions[v].y > 16.5) segment = std::max(segment, moved);
  }
  EXPECT_GT(segment, 1.5);  // the distal phalanx (about 2.3 cm) turns through 60 degrees
  EXPECT_EQ(far, 0) << "skin more than 4 cm from the DIP moved";
}

TEST(CliScript, TheFirstFailingLineStopsWithItsNumber) {
  const TempDir dir;
  write_text(dir / "s.txt",
             "# bend, then a mistake\n"
             "pose pip.flex 30\n"
             "wrinkle axis pip 169 161\n"
             "save out.rig.json\n");
  const RunResult run = run_handrig({"script", dir / "s.txt", kRig});
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, dir / "s.txt" + ":3: axis point 169 is not on the line of wrinkle pip\n");
  EXPECT_FALSE(fs::exists(dir / "out.rig.json"));
}

TEST(CliScript, BadLinesSayWhatIsWrong) {
  const TempDir dir;
  const auto error = [&](const std::string& script) {
    write_text(dir / "s.txt", script);
    const RunResult run = run_handrig({"script", dir / "s.txt", kRig});
    EXPECT_EQ(run.status, 1) << script;
    return run.err;
  };
  EXPECT_EQ(error("\n\nspwan standard\n"), dir / "s.txt" + ":3: unknown command \"spwan\" (see README, Scripting)\n");
  EXPECT_EQ(error("pick 10\n"), dir / "s.txt" + ":1: usage: pick X Y\n");
  EXPECT_EQ(error("size 400x400\npick 1 1\n"), dir / "s.txt" + ":2: the pick at pixel (1, 1) hits nothing: the ray misses the skin\n");
  EXPECT_EQ(error("joint parent mcp pip\n"), dir / "s.txt" + ":1: joint pip is below mcp: making it mcp's parent would form a cycle\n");
  EXPECT_EQ(error("undo\n"), dir / "s.txt" + ":1: nothing to undo\n");
}

TEST(CliScript, ScreenshotRendersTheViewAtTheViewportSize) {
  const TempDir dir;
  write_text(dir / "s.txt", "size 320x240\nview back\nscreenshot shot.png\npose pip.flex 90\nscreenshot bent.png\n");
  const RunResult run = run_handrig({"script", dir / "s.txt", kRig});
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string png = read_file(dir / "shot.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // IHDR: width and height, big-endian, at bytes 16 and 20.
  const auto be32 = [&](std::size_t at) {
    return (unsigned(static_cast<unsigned char>(png[at])) << 24) | (unsigned(static_cast<unsigned char>(png[at + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(png[at + 2])) << 8) | unsigned(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 320u);
  EXPECT_EQ(be32(20), 240u);
  EXPECT_NE(read_file(dir / "bent.png"), png);  // the pose shows
}

TEST(CliScript, UndoRedoAndSaveThroughTheScript) {
  const TempDir dir;
  write_text(dir / "s.txt",
             "pose pip.flex 30\n"
             "pose mcp.flex 20\n"
             "undo\n"
             "undo\n"
             "redo\n"
             "save out.rig.json\n");
  const RunResult run = run_handrig({"script", dir / "s.txt", kRig});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "undid pose mcp\nundid pose pip\nredid pose pip\nsaved " + (dir / "out.rig.json") + "\n");
  const std::string saved = read_file(dir / "out.rig.json");
  EXPECT_NE(saved.find("\"pose\": {\n    \"pip\": {\n      \"flex\": 30.0\n    }\n  }"), std::string::npos);
  EXPECT_EQ(run_handrig({"validate", dir / "out.rig.json"}).status, 0);
}

TEST(CliScript, Usage) {
  EXPECT_EQ(run_handrig({"script"}).status, 2);
  EXPECT_EQ(run_handrig({"script", "a.txt", kRig, "extra"}).status, 2);
  const RunResult help = run_handrig({"script", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, HasSubstr("usage: handrig script SCRIPT.txt [RIG.json]"));
  const RunResult missing = run_handrig({"script", "/nonexistent/s.txt", kRig});
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.err, "/nonexistent/s.txt: no such file\n");
}

TEST(CliScript, WithoutARigUsesTheBundledOneOrSaysItNeedsOne) {
  const TempDir dir;
  write_text(dir / "s.txt", "print summary\n");
  const RunResult run = run_handrig({"script", dir / "s.txt"});
  if (fs::exists(source_path("assets/hand.rig.json"))) {
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_THAT(run.out, HasSubstr("hand.rig.json"));
  } else {
    EXPECT_EQ(run.status, 2);
    EXPECT_THAT(run.err, HasSubstr("script: needs a rig: give RIG.json (the bundled assets/hand.rig.json is not there)"));
  }
}

TEST(CliScript, SaysWhenANewerAutosaveExists) {
  const TempDir dir;
  fs::copy_file(kRig, dir / "finger.rig.json");
  fs::copy_file(source_path("tests/data/rigs/finger.obj"), dir / "finger.obj");
  fs::copy_file(kRig, dir / "finger.rig.autosave.json");
  fs::last_write_time(dir / "finger.rig.autosave.json", fs::last_write_time(dir / "finger.rig.json") + std::chrono::seconds(5));
  write_text(dir / "s.txt", "print selection\n");
  const RunResult run = run_handrig({"script", dir / "s.txt", dir / "finger.rig.json"});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "handrig: note: " + (dir / "finger.rig.autosave.json") + " is newer than " + (dir / "finger.rig.json") +
                         " (the editor would offer to recover it); the script uses " + (dir / "finger.rig.json") + "\n");
}

}  // namespace
}  // namespace handrig::cli_test
