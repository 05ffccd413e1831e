#include "editor/rig_commands.h"

#include "dffd/error.h"
#include "editor/rig_edit_command.h"

namespace handrig::editor {

std::unique_ptr<Command> set_degree(int degree) {
  return rig_edit("set DFFD degree", [degree](const EditorState& state) {
    if (degree != 1 && degree != 3) throw InputError("the DFFD degree is 1 or 3, got " + std::to_string(degree));
    RigEdit edit{state.rig(), state.selection, {}};
    edit.rig.dffd.degree = degree;
    return edit;
  });
}

std::unique_ptr<Command> autorig_command(std::optional<Skeleton> skeleton, AutorigOptions options) {
  return replace_document("auto-rig", [skeleton = std::move(skeleton), options](const EditorState& state) {
    RigDocument next = state.document();
    next.rig = autorig(state.mesh(), skeleton ? *skeleton : state.rig().skeleton, state.rig().mesh_path, options);
    next.rig.dffd = state.rig().dffd;
    return next;
  });
}

std::unique_ptr<Command> morph_command(MorphParameters parameters) {
  return replace_document("morph", [parameters = std::move(parameters)](const EditorState& state) {
    MorphResult result = morph(state.rig(), state.mesh(), parameters);
    RigDocument next = state.document();
    next.rig = std::move(result.rig);
    next.mesh = std::move(result.mesh);
    next.mesh_file.clear();
    return next;
  });
}

}  // namespace handrig::editor
