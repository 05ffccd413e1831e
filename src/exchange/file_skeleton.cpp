#include "exchange/file_skeleton.h"

#include <cmath>
#include <set>

#include "dffd/error.h"
#include "mesh/hand_generator.h"
#include "rig/hand_skeleton.h"
#include "rig/rigid.h"

namespace handrig::exchange {
namespace {

const char* const kFingers[] = {"index", "middle", "ring", "pinky"};

std::map<std::string, glm::dvec3> template_centres() {
  std::map<std::string, glm::dvec3> c;
  for (const HandJoint& j : default_hand_joints()) c[j.name] = j.center;
  return c;
}

/// The direction the joint `name`'s frame is built on: its bone's (to the next joint along its
/// digit, or for last joints to the tip when there is one, else along the segment before), or the
/// hand's long axis.
glm::dvec3 bone_of(const std::string& name, const std::map<std::string, glm::dvec3>& c, const std::map<std::string, glm::dvec3>& tips) {
  const auto dir = [&](const std::string& from, const std::string& to) { return glm::normalize(c.at(to) - c.at(from)); };
  // The wrist and the thumb's saddle joint turn against the palm: their frame is the hand's, so a
  // thumb spread at rest keeps the axes that abducting it would keep.
  if (name == "wrist" || name == "thumb_cmc") return dir("wrist", "middle_mcp");
  const std::string digit = name.substr(0, name.find('_'));
  const std::string seg = name.substr(name.find('_') + 1);
  const std::vector<std::string> chain =
      digit == "thumb" ? std::vector<std::string>{"cmc", "mcp", "ip"} : std::vector<std::string>{"cmc", "mcp", "pip", "dip"};
  for (std::size_t k = 0; k + 1 < chain.size(); ++k)
    if (chain[k] == seg) return dir(name, digit + "_" + chain[k + 1]);
  if (const auto tip = tips.find(digit + "_tip"); tip != tips.end() && glm::length(tip->second - c.at(name)) > 0)
    return glm::normalize(tip->second - c.at(name));
  return dir(digit + "_" + chain[chain.size() - 2], name);
}

struct Frame {
  glm::dvec3 e1, e2, e3;
};

/// Along the bone, towards the palm (square to the bone), and e1 x e2.
Frame local_frame(const glm::dvec3& bone, const glm::dvec3& back) {
  const glm::dvec3 palmar = -back;
  glm::dvec3 e2 = palmar - bone * glm::dot(palmar, bone);
  if (glm::length(e2) < 1e-9) e2 = glm::cross(bone, glm::dvec3{1, 0, 0});
  if (glm::length(e2) < 1e-9) e2 = glm::cross(bone, glm::dvec3{0, 1, 0});
  e2 = glm::normalize(e2);
  return {bone, e2, glm::cross(bone, e2)};
}

}  // namespace

Skeleton hand_skeleton_at(const std::map<std::string, glm::dvec3>& centres, const std::map<std::string, glm::dvec3>& tips, bool left) {
  const std::map<std::string, glm::dvec3> ref = template_centres();
  const KnuckleFrame ref_frame = knuckle_frame(ref, false);
  const KnuckleFrame frame = knuckle_frame(centres, left);
  std::vector<HandJoint> joints = default_hand_joints();
  for (HandJoint& j : joints) {
    const Frame from = local_frame(bone_of(j.name, ref, {}), ref_frame.back);
    const Frame to = local_frame(bone_of(j.name, centres, tips), frame.back);
    j.center = centres.at(j.name);
    for (HandDof& d : j.dofs) {
      // A mirror turns a rotation about `a` into one about -M a: in the local frames, whose third
      // vector e1 x e2 does not mirror, that negates the first two coordinates.
      const double s = left ? -1.0 : 1.0;
      d.axis = glm::normalize(to.e1 * (s * glm::dot(d.axis, from.e1)) + to.e2 * (s * glm::dot(d.axis, from.e2)) + to.e3 * glm::dot(d.axis, from.e3));
    }
  }
  return hand_skeleton(joints);
}

std::optional<FileSkeleton> file_hand_skeleton(const MeshFileInfo& info, const std::string& file,
                                               const std::map<std::string, std::string>& joint_map) {
  if (info.joints.empty()) return std::nullopt;
  struct Found {
    std::string file_name;
    MappedName mapped;
    glm::dvec3 position;
  };
  std::vector<Found> found;
  std::vector<std::string> unknown;
  int sides[3] = {0, 0, 0};
  for (const MeshFileInfo::Joint& j : info.joints) {
    std::optional<MappedName> m;
    if (const auto it = joint_map.find(j.name); it != joint_map.end()) m = MappedName{it->second, Side::Unknown};
    else m = map_joint_name(j.name);
    if (!m) {
      unknown.push_back(j.name);
      continue;
    }
    ++sides[static_cast<int>(m->side)];
    found.push_back({j.name, *m, j.position});
  }
  FileSkeleton out;
  const Side named_side = sides[1] == 0 && sides[2] == 0 ? Side::Unknown : sides[2] > sides[1] ? Side::Left : Side::Right;
  std::map<std::string, glm::dvec3> centres;
  std::map<std::string, std::string> source;
  for (const Found& f : found) {
    if (f.mapped.side != Side::Unknown && f.mapped.side != named_side) continue;  // the other hand
    if (const auto it = source.find(f.mapped.joint); it != source.end())
      throw InputError(file + ": joints '" + it->second + "' and '" + f.file_name + "' both map to " + f.mapped.joint +
                       "; say which with --joint-map FILE");
    source[f.mapped.joint] = f.file_name;
    (f.mapped.joint.ends_with("_tip") ? out.tips : centres)[f.mapped.joint] = f.position;
  }
  for (const std::string& u : unknown) out.notes.push_back("joint '" + u + "' of the file is not a hand joint: left out");

  std::vector<std::string> missing;
  for (const HandJoint& j : default_hand_joints())
    if (!centres.count(j.name) && !j.name.ends_with("_cmc")) missing.push_back(j.name);
  if (!centres.count("thumb_cmc")) missing.push_back("thumb_cmc");
  if (!missing.empty()) {
    std::string m, u;
    for (const std::string& s : missing) m += (m.empty() ? "" : ", ") + s;
    for (const std::string& s : unknown) u += (u.empty() ? "" : ", ") + ("'" + s + "'");
    throw InputError(file + ": the file's skeleton has no joint for " + m +
                     (u.empty() ? std::string() : "; names not understood: " + u) +
                     "; map them with --joint-map FILE, or fit the default skeleton with --fit");
  }
  if (named_side != Side::Unknown) {
    out.side = named_side;
    out.side_from = "names";
  } else {
    out.side = left_from_geometry(centres) ? Side::Left : Side::Right;
    out.side_from = "geometry";
  }
  // A finger without a metacarpal joint (Mixamo, Unreal 4): placed where the bundled hand has it in
  // the knuckles' frame, scaled by the wrist-to-middle-MCP distance.
  const std::map<std::string, glm::dvec3> ref = template_centres();
  const KnuckleFrame rf = knuckle_frame(ref, false), tf = knuckle_frame(centres, out.side == Side::Left);
  const double scale = glm::distance(centres.at("middle_mcp"), centres.at("wrist")) / glm::distance(ref.at("middle_mcp"), ref.at("wrist"));
  for (const char* f : kFingers) {
    const std::string cmc = std::string(f) + "_cmc";
    if (centres.count(cmc)) continue;
    const glm::dvec3 r = ref.at(cmc) - ref.at("wrist");
    centres[cmc] = centres.at("wrist") + (tf.along * glm::dot(r, rf.along) + tf.across * glm::dot(r, rf.across) + tf.back * glm::dot(r, rf.back)) * scale;
    out.notes.push_back(cmc + ": not in the file; placed as in the bundled hand, between the wrist and " + f + "_mcp");
  }
  out.skeleton = hand_skeleton_at(centres, out.tips, out.side == Side::Left);
  for (std::size_t j = 0; j < out.skeleton.size(); ++j)
    if (const auto it = source.find(out.skeleton.joint(j).name); it != source.end()) out.skeleton.set_source_name(static_cast<int>(j), it->second);
  return out;
}

}  // namespace handrig::exchange
