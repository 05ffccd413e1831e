#include "editor/joint_commands.h"

#include "dffd/error.h"
#include "dffd/number_limits.h"
#include "editor/rig_edit_command.h"
#include "editor/rig_lookup.h"
#include "rig/skeleton_fit.h"

namespace handrig::editor {
namespace {

void check_new_name(const Skeleton& skeleton, const std::string& name) {
  if (name.empty()) throw InputError("a joint needs a name");
  if (skeleton.find(name)) throw InputError("a joint is already called \"" + name + "\"");
}

std::optional<int> parent_index(const Skeleton& skeleton, const std::optional<std::string>& parent) {
  if (!parent) return std::nullopt;
  return joint_index_of(skeleton, *parent);
}

}  // namespace

std::unique_ptr<Command> add_joint(std::string name, std::optional<std::string> parent, glm::dvec3 center) {
  return rig_edit("add joint", [=](const EditorState& state) {
    const Skeleton& skeleton = state.rig().skeleton;
    check_new_name(skeleton, name);
    require_magnitude_xyz(center, "joint " + name + ": the centre");
    Joint joint;
    joint.name = name;
    joint.center = center;
    if (const std::optional<int> p = parent_index(skeleton, parent)) {
      joint.parent = *p;
      joint.dofs = skeleton.joint(*p).dofs;
    } else {
      joint.dofs = {Dof{"flex", {-1, 0, 0}, -90, 90}};
    }
    std::vector<Joint> joints = skeleton.joints();
    joints.push_back(joint);
    RigEdit edit{state.rig(), state.selection, {}};
    edit.rig.skeleton = Skeleton(std::move(joints));
    edit.selection.joint = name;
    return edit;
  });
}

std::unique_ptr<Command> remove_joint(std::string name) {
  return rig_edit("remove joint", [=](const EditorState& state) {
    const Rig& rig = state.rig();
    const int j = joint_index_of(rig.skeleton, name);
    for (const Wrinkle& w : rig.wrinkles)
      if (w.joint == name) throw InputError("wrinkle " + w.name + " is at joint " + name + ": delete the wrinkle first");
    if (rig.skeleton.size() == 1) throw InputError("joint " + name + " is the skeleton's only joint; a skeleton needs one");
    const int parent = rig.skeleton.joint(j).parent;
    std::vector<Joint> joints;
    for (const Joint& joint : rig.skeleton.joints()) {
      if (joint.name == name) continue;
      Joint kept = joint;
      if (kept.parent == j) kept.parent = parent;
      // Indices after j shift down by one.
      if (kept.parent > j) --kept.parent;
      joints.push_back(kept);
    }
    RigEdit edit{rig, state.selection, {}};
    edit.rig.skeleton = Skeleton(std::move(joints));
    if (edit.rig.pose) edit.rig.pose->erase(name);
    if (edit.selection.joint == name) edit.selection.joint.reset();
    return edit;
  });
}

std::unique_ptr<Command> rename_joint(std::string name, std::string new_name) {
  return rig_edit("rename joint", [=](const EditorState& state) {
    const Rig& rig = state.rig();
    const int j = joint_index_of(rig.skeleton, name);
    if (new_name == name) throw InputError("joint " + name + " already has that name");
    check_new_name(rig.skeleton, new_name);
    std::vector<Joint> joints = rig.skeleton.joints();
    joints[j].name = new_name;
    RigEdit edit{rig, state.selection, {}};
    edit.rig.skeleton = Skeleton(std::move(joints));
    for (Wrinkle& w : edit.rig.wrinkles)
      if (w.joint == name) w.joint = new_name;
    if (edit.rig.pose)
      if (auto node = edit.rig.pose->extract(name)) {
        node.key() = new_name;
        edit.rig.pose->insert(std::move(node));
      }
    if (edit.selection.joint == name) edit.selection.joint = new_name;
    return edit;
  });
}

std::unique_ptr<Command> set_joint_parent(std::string name, std::optional<std::string> parent) {
  return rig_edit("re-parent joint", [=](const EditorState& state) {
    const Rig& rig = state.rig();
    const int j = joint_index_of(rig.skeleton, name);
    const std::optional<int> p = parent_index(rig.skeleton, parent);
    if (p && rig.skeleton.is_ancestor(j, *p))
      throw InputError(*p == j ? "joint " + name + " cannot be its own parent"
                               : "joint " + *parent + " is below " + name + ": making it " + name + "'s parent would form a cycle");
    std::vector<Joint> joints = rig.skeleton.joints();
    joints[j].parent = p ? *p : -1;
    RigEdit edit{rig, state.selection, {}};
    edit.rig.skeleton = Skeleton(std::move(joints));
    return edit;
  });
}

std::unique_ptr<Command> move_joint_center(std::string name, glm::dvec3 center) {
  return rig_edit("move joint", [=](const EditorState& state) {
    const int j = joint_index_of(state.rig().skeleton, name);
    require_magnitude_xyz(center, "joint " + name + ": the centre");
    RigEdit edit{state.rig(), state.selection, {}};
    edit.rig.skeleton.set_center(j, center);
    return edit;
  }, "move joint " + name);
}

std::unique_ptr<Command> fit_skeleton() {
  return rig_edit("fit skeleton", [](const EditorState& state) {
    RigEdit edit{state.rig(), state.selection, {}};
    edit.rig.skeleton = fit_skeleton_to_wrinkles(state.rig());
    return edit;
  });
}

}  // namespace handrig::editor
