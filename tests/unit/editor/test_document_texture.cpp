// The mesh file's base-colour texture comes with the document, read once with the mesh: an import
// of a textured glTF hand has it, its rig saved and opened again has the same pixels, and a rig
// whose mesh has no texture has none.
#include <gtest/gtest.h>

#include "editor/document_files.h"
#include "editor/import_document.h"
#include "support/hand_family.h"
#include "support/temp_dir.h"

namespace handrig::editor {
namespace {

class DocumentTexture : public testing::TempDirTest {};

TEST_F(DocumentTexture, ComesWithTheImportAndWithTheSavedRigOpenedAgain) {
  const std::string glb = path("hand.glb");
  testing::write_skinned_gltf(glb, testing::metre_hand_down_y(HANDRIG_SOURCE_DIR), testing::webxr_name);
  testing::add_checker_texture(glb, 64, 4, {220, 30, 30}, {30, 60, 220});

  const ImportedDocument imported = imported_document(glb);
  ASSERT_TRUE(imported.document.base_colour);
  EXPECT_EQ(imported.document.base_colour->width, 64);
  EXPECT_EQ(imported.document.base_colour->height, 64);
  ASSERT_EQ(imported.document.base_colour->rgba.size(), 64u * 64u * 4u);
  // The checker's first square is `a`, the next one along a row `b`.
  EXPECT_EQ(imported.document.base_colour->rgba[0], 220);
  EXPECT_EQ(imported.document.base_colour->rgba[16 * 4 + 2], 220);

  write_document(imported.document, path("hand.rig.json"), false);
  const RigDocument opened = open_document(path("hand.rig.json"));
  ASSERT_TRUE(opened.base_colour);
  EXPECT_EQ(opened.base_colour->rgba, imported.document.base_colour->rgba);
}

TEST_F(DocumentTexture, IsNoneForAMeshWithoutOne) {
  const std::string glb = path("hand.glb");
  testing::write_skinned_gltf(glb, testing::metre_hand_down_y(HANDRIG_SOURCE_DIR), testing::webxr_name);
  const ImportedDocument imported = imported_document(glb);
  EXPECT_FALSE(imported.document.base_colour);
  write_document(imported.document, path("hand.rig.json"), false);
  EXPECT_FALSE(open_document(path("hand.rig.json")).base_colour);
}

}  // namespace
}  // namespace handrig::editor
