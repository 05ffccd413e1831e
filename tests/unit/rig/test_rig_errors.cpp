// Every class of bad rig file in DESIGN.md §4 (tests/data/rigs/bad, made by make_bad_rigs.py) is
// rejected with one message naming the file, the JSON pointer and the problem.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dffd/error.h"
#include "rig/rig_file.h"
#include "support/rig_fixtures.h"

namespace handrig {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

struct BadRig {
  const char* name;     ///< bad/NAME.rig.json
  const char* pointer;  ///< the place the message must name ("" for none, e.g. syntax)
  const char* what;     ///< and a part of the problem's description
};

void PrintTo(const BadRig& bad, std::ostream* os) { *os << bad.name; }

class RigErrors : public ::testing::TestWithParam<BadRig> {};

TEST_P(RigErrors, NamesFilePointerAndProblem) {
  const BadRig& bad = GetParam();
  const std::string path = testing::kRigData + "bad/" + bad.name + ".rig.json";
  std::string message;
  try {
    load_rig(path);
    FAIL() << path << " was accepted";
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_THAT(message, StartsWith(path + ": " + bad.pointer));
  EXPECT_THAT(message, HasSubstr(bad.what));
}

INSTANTIATE_TEST_SUITE_P(
    EveryClass, RigErrors,
    ::testing::Values(
        BadRig{"syntax", "line 1490, column 4: ", "syntax error"},
        BadRig{"non-finite", "/control_points/0/weight: ", "out of range"},
        BadRig{"format", "/format: ", "not a handrig-rig file"},
        BadRig{"major-version", "/version: ", "version 2.0 is not supported"},
        BadRig{"wrong-type", "/control_points/3/position: ", "expected an array of 3 numbers, got a string"},
        BadRig{"missing-field", "/control_points/2/position: ", "required field is missing"},
        BadRig{"missing-skeleton", "/skeleton: ", "required field is missing"},
        BadRig{"duplicate-id", "/control_points/5/id: ", "duplicate control point id 104"},
        BadRig{"duplicate-joint", "/skeleton/joints/1/name: ", "duplicate joint name \"mcp\""},
        BadRig{"duplicate-wrinkle", "/wrinkles/1/name: ", "duplicate wrinkle name \"mcp\""},
        BadRig{"dangling-point", "/wrinkles/1/influenced_points/49: ", "control point 77 does not exist"},
        BadRig{"dangling-axis-point", "/wrinkles/1/axis_points/1: ", "control point 77 does not exist"},
        BadRig{"dangling-joint", "/wrinkles/0/joint: ", "joint \"thumb\" does not exist"},
        BadRig{"dangling-dof", "/wrinkles/1/dof: ", "joint pip has no DOF \"twist\""},
        BadRig{"dangling-parent", "/skeleton/joints/1/parent: ", "joint \"wrist\" does not exist"},
        BadRig{"dangling-axis-from", "/wrinkles/1/axis_from: ", "wrinkle \"wrist\" does not exist"},
        BadRig{"dangling-inflation", "/wrinkles/1/inflation_point: ", "control point 77 does not exist"},
        BadRig{"joint-cycle", "/skeleton/joints/0/parent: ", "form a cycle"},
        BadRig{"axis-from-cycle", "/wrinkles/0/axis_from: ", "form a cycle"},
        BadRig{"empty-source-name", "/skeleton/joints/1/source_name: ", "must not be empty"},
        BadRig{"duplicate-source-name", "/skeleton/joints/1/source_name: ", "duplicate source name \"Bone.001\" (also /skeleton/joints/0)"},
        BadRig{"zero-axis", "/skeleton/joints/1/dofs/0/axis: ", "zero-length axis"},
        BadRig{"same-axis-points", "/wrinkles/0/axis_points: ", "zero-length axis"},
        BadRig{"axis-point-outside", "/wrinkles/0/axis_points/1: ", "is not one of the wrinkle's points"},
        BadRig{"no-axis", "/wrinkles/0: ", "needs \"axis_points\" or \"axis_from\""},
        BadRig{"two-axes", "/wrinkles/0: ", "not both"},
        BadRig{"constraint-away", "/control_points/30/position: ", "must sit on its vertex: vertex 113"},
        BadRig{"constraint-no-vertex", "/control_points/30: ", "needs \"vertex\""},
        BadRig{"vertex-out-of-range", "/control_points/30/vertex: ", "vertex 100000 is out of range"},
        BadRig{"vertex-bound-twice", "/control_points/31/position: ", "at the same place as /control_points/30"},
        BadRig{"triangle-out-of-range", "/control_points/0/triangle: ", "triangle 5000 is out of range"},
        BadRig{"degree", "/dffd/degree: ", "degree must be 1 or 3, got 2"},
        BadRig{"negative-weight", "/control_points/0/weight: ", "greater than 0"},
        BadRig{"min-above-max", "/skeleton/joints/1/dofs/0: ", "min (100) is greater than max (10)"},
        BadRig{"curve-not-increasing", "/wrinkles/1/inflation_curve/2: ", "angles must increase"},
        BadRig{"curve-not-positive", "/wrinkles/1/inflation_curve/1: ", "greater than 0"},
        BadRig{"inflation-not-inflation", "/wrinkles/1/inflation_point: ", "not an inflation point"},
        BadRig{"closed-too-short", "/wrinkles/0/closed: ", "at least 3 points"},
        BadRig{"pose-unknown-joint", "/pose/dip: ", "joint \"dip\" does not exist"},
        BadRig{"pose-unknown-dof", "/pose/pip/abduct: ", "has no DOF \"abduct\""},
        BadRig{"coincident-points", "/control_points/1/position: ", "at the same place as /control_points/0/position"},
        BadRig{"mesh-missing", "/mesh/path: ", "does not exist"},
        BadRig{"mesh-unreadable", "/mesh/path: ", "vertex 7 does not exist"},
        BadRig{"mesh-non-manifold", "/mesh/path: ", "non-manifold"}),
    [](const auto& info) {
      std::string name = info.param.name;
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

}  // namespace
}  // namespace handrig
