#include "app/pose_args.h"

#include <iostream>

#include "rig/pose_file.h"

namespace handrig::app {

std::vector<OptionSpec> with_pose_options(std::vector<OptionSpec> others) {
  others.insert(others.begin(), {{"pose", true}, {"set", true, true}});
  return others;
}

ResolvedPose pose_from_args(const ParsedArgs& args, const Rig& rig, const std::string& usage) {
  ResolvedPose resolved = resolve_pose(rig.skeleton, requested_pose(args, rig, usage), "--set");
  for (const std::string& line : resolved.clamped) std::cerr << "handrig: warning: " << line << " (its limit)\n";
  return resolved;
}

PoseAngles requested_pose(const ParsedArgs& args, const Rig& rig, const std::string& usage) {
  PoseAngles pose = rig.pose.value_or(PoseAngles{});
  if (const auto file = args.value("pose")) pose = read_pose(*file, rig.skeleton);
  for (const std::string& set : args.values("set")) {
    const std::size_t dot = set.find('.');
    const std::size_t equals = set.find('=');
    if (dot == std::string::npos || equals == std::string::npos || dot == 0 || equals < dot + 2)
      throw UsageError("--set " + set + ": expected JOINT.DOF=DEGREES, e.g. index_pip.flex=90", usage);
    const std::string value = set.substr(equals + 1);
    const std::optional<double> degrees = parse_number(value);
    if (!degrees) throw UsageError("--set " + set + ": \"" + value + "\" is not a number of degrees", usage);
    pose[set.substr(0, dot)][set.substr(dot + 1, equals - dot - 1)] = *degrees;
  }
  return pose;
}

}  // namespace handrig::app
