#include "editor/import_document.h"

#include <filesystem>

#include "exchange/hand_import.h"
#include "rig/autorig.h"

namespace handrig::editor {

ImportedDocument imported_document(const std::string& path) {
  exchange::ImportedHand hand = exchange::import_hand(path, {});
  ImportedDocument out;
  out.document.mesh_file = std::filesystem::absolute(path).string();
  AutorigOptions options;
  options.tips = hand.tips;
  out.document.rig = autorig(hand.mesh, hand.skeleton, out.document.mesh_file, options);
  out.document.rig.units = hand.info.units;
  out.document.rig.up_axis = hand.info.up_axis;
  out.document.rig.left = hand.left;
  out.document.mesh = std::move(hand.mesh);
  if (!hand.info.base_colour.rgba.empty())
    out.document.base_colour = std::make_shared<const MeshFileInfo::Image>(std::move(hand.info.base_colour));
  out.skeleton_from = hand.skeleton_from;
  out.notes = std::move(hand.notes);
  return out;
}

}  // namespace handrig::editor
