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

RigDocument autorigged(RigDocument document, const std::optional<Skeleton>& skeleton, const AutorigOptions& options) {
  const DffdOptions dffd = document.rig.dffd;
  document.rig = autorig(document.mesh, skeleton ? *skeleton : document.rig.skeleton, document.rig.mesh_path, options);
  document.rig.dffd = dffd;
  return document;
}

RigDocument morphed(RigDocument document, const MorphParameters& parameters) {
  MorphResult result = morph(document.rig, document.mesh, parameters);
  document.rig = std::move(result.rig);
  document.mesh = std::move(result.mesh);
  document.mesh_file.clear();
  return document;
}

std::unique_ptr<Command> autorig_command(std::optional<Skeleton> skeleton, AutorigOptions options) {
  return replace_document("auto-rig", [skeleton = std::move(skeleton), options](const EditorState& state) {
    return autorigged(state.document(), skeleton, options);
  });
}

std::unique_ptr<Command> morph_command(MorphParameters parameters) {
  return replace_document("morph", [parameters = std::move(parameters)](const EditorState& state) {
    return morphed(state.document(), parameters);
  });
}

}  // namespace handrig::editor
