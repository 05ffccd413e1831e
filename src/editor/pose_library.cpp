#include "editor/pose_library.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "dffd/error.h"
#include "editor/shown_angle.h"

namespace handrig::editor {
namespace {

constexpr const char* kPoseSuffix = ".pose.json";

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

std::vector<LibraryPose> library_poses(const std::string& folder) {
  namespace fs = std::filesystem;
  std::vector<LibraryPose> poses;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return poses;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    const std::string file = entry.path().filename().string();
    if (entry.is_regular_file(error) && ends_with(file, kPoseSuffix))
      poses.push_back({file.substr(0, file.size() - std::string(kPoseSuffix).size()), entry.path().string()});
  }
  std::sort(poses.begin(), poses.end(), [](const LibraryPose& a, const LibraryPose& b) { return a.name < b.name; });
  return poses;
}

PoseAngles blended_pose(const Skeleton& skeleton, const JointAngles& from, const PoseAngles& target, double weight) {
  weight = std::clamp(weight, 0.0, 1.0);
  for (const auto& [joint, dofs] : target) {
    const std::optional<int> j = skeleton.find(joint);
    if (!j) throw InputError("the pose names joint " + joint + ", which the skeleton does not have");
    for (const auto& [dof, angle] : dofs)
      if (!skeleton.find_dof(*j, dof)) throw InputError("joint " + joint + " has no DOF \"" + dof + "\"");
  }
  PoseAngles pose;
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const Joint& joint = skeleton.joint(static_cast<int>(j));
    const auto named = target.find(joint.name);
    for (std::size_t d = 0; d < joint.dofs.size(); ++d) {
      double to = 0;
      if (named != target.end())
        if (const auto a = named->second.find(joint.dofs[d].name); a != named->second.end()) to = a->second;
      const double now = j < from.size() ? from[j][d] : 0;
      pose[joint.name][joint.dofs[d].name] = shown_angle(now + weight * (to - now));
    }
  }
  return pose;
}

std::string digit_prefix(const std::string& joint) {
  const std::size_t cut = joint.find('_');
  return cut == std::string::npos ? std::string() : joint.substr(0, cut);
}

PoseAngles pose_of(const Skeleton& skeleton, const JointAngles& angles) {
  PoseAngles pose;
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const Joint& joint = skeleton.joint(static_cast<int>(j));
    for (std::size_t d = 0; d < joint.dofs.size(); ++d) pose[joint.name][joint.dofs[d].name] = j < angles.size() ? angles[j][d] : 0;
  }
  return pose;
}

namespace {

/// The first joint (in skeleton order) of digit `digit`.
std::optional<int> first_joint_of(const Skeleton& skeleton, const std::string& digit) {
  for (std::size_t j = 0; j < skeleton.size(); ++j)
    if (digit_prefix(skeleton.joint(static_cast<int>(j)).name) == digit) return static_cast<int>(j);
  return std::nullopt;
}

/// copied_digit_pose, each angle through `map(source joint, dof, target joint, target dof, angle)`.
template <typename Map>
PoseAngles digit_pose(const Skeleton& skeleton, const JointAngles& angles, const std::string& from, const std::string& to, Map map) {
  PoseAngles pose = pose_of(skeleton, angles);
  int copied = 0;
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const Joint& source = skeleton.joint(static_cast<int>(j));
    if (digit_prefix(source.name) != from) continue;
    const std::optional<int> t = skeleton.find(to + source.name.substr(from.size()));
    if (!t) continue;
    for (std::size_t d = 0; d < source.dofs.size(); ++d)
      if (const auto td = skeleton.find_dof(*t, source.dofs[d].name)) {
        pose[skeleton.joint(*t).name][source.dofs[d].name] = map(source, source.dofs[d], skeleton.joint(*t), skeleton.joint(*t).dofs[*td], angles[j][d]);
        ++copied;
      }
  }
  if (copied == 0) throw InputError("digits " + from + " and " + to + " have no joints in common (" + from + "_X and " + to + "_X)");
  return pose;
}

}  // namespace

PoseAngles mirrored_digit_pose(const Skeleton& skeleton, const JointAngles& angles, const std::string& from, const std::string& to) {
  const auto a = first_joint_of(skeleton, from), b = first_joint_of(skeleton, to);
  glm::dvec3 normal{0, 0, 0};
  if (a && b) normal = skeleton.joint(*b).center - skeleton.joint(*a).center;
  const bool reflect = glm::length(normal) > 0;
  if (reflect) normal = glm::normalize(normal);
  return digit_pose(skeleton, angles, from, to, [&](const Joint&, const Dof& dof, const Joint&, const Dof& target, double angle) {
    double sign = 1;
    if (reflect) {
      // A rotation about `axis`, mirrored by M, is the same angle about -M axis (axes are pseudovectors).
      const glm::dvec3 mirrored = -(dof.axis - normal * (2 * glm::dot(normal, dof.axis)));
      const double c = glm::dot(mirrored, target.axis);
      if (std::abs(c) >= 0.5) sign = c > 0 ? 1 : -1;
    }
    return std::clamp(sign * angle, target.min, target.max);
  });
}

PoseAngles copied_digit_pose(const Skeleton& skeleton, const JointAngles& angles, const std::string& from, const std::string& to) {
  return digit_pose(skeleton, angles, from, to, [](const Joint&, const Dof&, const Joint&, const Dof&, double angle) { return angle; });
}

}  // namespace handrig::editor
