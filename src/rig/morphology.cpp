#include "rig/morphology.h"

#include <algorithm>
#include <functional>

#include "dffd/deformer.h"
#include "dffd/error.h"
#include "mesh/normals.h"
#include "rig/posing.h"
#include "rig/rig_json.h"

namespace handrig {
namespace {

const char* const kDigits[] = {"thumb", "index", "middle", "ring", "pinky"};

/// The rig's movable geometry: control point positions and joint centres and axes.
struct Shape {
  std::vector<glm::dvec3> points;
  std::vector<glm::dvec3> centers;
  std::vector<std::array<glm::dvec3, 2>> axes;
};

/// The joints of a digit from its base joint on (the thumb's from its CMC).
std::vector<int> digit_joints(const Skeleton& s, const std::string& digit) {
  std::vector<std::string> names = digit == "thumb" ? std::vector<std::string>{"thumb_cmc", "thumb_mcp", "thumb_ip"}
                                                    : std::vector<std::string>{digit + "_mcp", digit + "_pip", digit + "_dip"};
  std::vector<int> out;
  for (const std::string& n : names) {
    const std::optional<int> j = s.find(n);
    if (!j) throw InputError("morphology: the skeleton has no joint \"" + n + "\"");
    out.push_back(*j);
  }
  return out;
}

}  // namespace

std::vector<std::string> morph_parameter_names() {
  std::vector<std::string> names;
  for (const char* d : kDigits) names.push_back(std::string("finger_length.") + d);
  names.push_back("hand_thickness");
  names.push_back("thumb_spread");
  return names;
}

MorphResult morph(const Rig& rig, const Mesh& mesh, const MorphParameters& parameters) {
  const Skeleton& skeleton = rig.skeleton;
  const std::vector<std::string> known = morph_parameter_names();
  for (const auto& [name, value] : parameters) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("morphology: unknown parameter \"" + name + "\" (known: " + list + ")");
    }
    const bool factor = name != "thumb_spread";
    if (factor && !(value > 0.2 && value < 5))
      throw InputError("morphology: " + name + " is a factor between 0.2 and 5, got " + format_number(value, 6));
    if (!factor && !(value >= -30 && value <= 30))
      throw InputError("morphology: thumb_spread is in degrees between -30 and 30, got " + format_number(value, 6));
  }

  const PointMotions motions = assign_point_motions(rig);
  Shape shape;
  for (const RigPoint& p : rig.points) shape.points.push_back(p.position);
  for (const Joint& j : skeleton.joints()) {
    shape.centers.push_back(j.center);
    shape.axes.push_back({j.dofs[0].axis, j.dofs.size() > 1 ? j.dofs[1].axis : glm::dvec3{}});
  }
  // The joint moving each point; a digit's edit moves the points of its joints.
  const auto moved_by = [&](std::size_t k, const std::vector<int>& joints) {
    const PointMotion& m = motions.motions[k];
    return m.role != PointMotion::Role::Still && std::find(joints.begin(), joints.end(), m.joints.front()) != joints.end();
  };

  if (const auto it = parameters.find("hand_thickness"); it != parameters.end()) {
    const int wrist = *skeleton.find("wrist");
    const glm::dvec3 up = glm::normalize(shape.centers[*skeleton.find("middle_mcp")] - shape.centers[wrist]);
    const glm::dvec3 back = glm::normalize(glm::cross(up, shape.axes[wrist][0]));  // away from the palm
    const glm::dvec3 origin = shape.centers[wrist];
    const auto squash = [&](glm::dvec3& p) { p += back * ((it->second - 1) * glm::dot(p - origin, back)); };
    for (glm::dvec3& p : shape.points) squash(p);
    for (glm::dvec3& c : shape.centers) squash(c);
  }
  for (const char* digit : kDigits) {
    const auto it = parameters.find(std::string("finger_length.") + digit);
    if (it == parameters.end()) continue;
    const std::vector<int> joints = digit_joints(skeleton, digit);
    const glm::dvec3 base = shape.centers[joints[0]];
    const glm::dvec3 along = glm::normalize(shape.centers[joints[2]] - base);
    const auto stretch = [&](glm::dvec3& p) { p += along * ((it->second - 1) * std::max(0.0, glm::dot(p - base, along))); };
    for (std::size_t k = 0; k < shape.points.size(); ++k)
      if (moved_by(k, joints)) stretch(shape.points[k]);
    for (std::size_t j = 1; j < joints.size(); ++j) stretch(shape.centers[joints[j]]);
  }
  if (const auto it = parameters.find("thumb_spread"); it != parameters.end()) {
    const std::vector<int> joints = digit_joints(skeleton, "thumb");
    const Joint& cmc = skeleton.joint(joints[0]);
    const std::optional<int> abduct = skeleton.find_dof(joints[0], "abduct");
    if (!abduct) throw InputError("morphology: thumb_cmc has no \"abduct\" DOF to spread the thumb about");
    const Rigid turn = rotation_about(shape.centers[joints[0]], axis_rotation(cmc.dofs[*abduct].axis, it->second));
    for (std::size_t k = 0; k < shape.points.size(); ++k)
      if (moved_by(k, joints)) shape.points[k] = turn(shape.points[k]);
    for (const int j : joints) {
      shape.centers[j] = turn(shape.centers[j]);
      for (glm::dvec3& a : shape.axes[j]) a = turn.rotation * a;
    }
  }

  MorphResult out{rig, mesh};
  ControlPose pose;
  pose.positions = shape.points;
  const Deformer deformer(mesh.positions, rig.control_points(), rig.dffd);
  out.mesh.positions = deformer.deform(pose);
  refresh_normals(out.mesh);
  for (std::size_t k = 0; k < rig.points.size(); ++k) out.rig.points[k].position = shape.points[k];
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    out.rig.skeleton.set_center(static_cast<int>(j), shape.centers[j]);
    for (std::size_t d = 0; d < skeleton.joint(j).dofs.size(); ++d)
      out.rig.skeleton.set_axis(static_cast<int>(j), static_cast<int>(d), glm::normalize(shape.axes[j][d]));
  }
  return out;
}

}  // namespace handrig
