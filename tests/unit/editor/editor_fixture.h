#pragma once
// Shared by the editor tests: the one-finger rig opened in an Editor (one thread, so runs are
// repeatable), snapshots of the editor's state, and comparisons of posed skins.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "editor/document_files.h"
#include "editor/editor.h"
#include "support/rig_fixtures.h"

namespace handrig::editor::testing {

/// The finger rig's document, read once per test binary.
inline const RigDocument& finger_document() {
  static const RigDocument document = open_document(handrig::testing::kFingerRig);
  return document;
}

/// An editor on the finger rig: one thread, 400x400 pixels.
inline Editor finger_editor(EditorOptions options = {}) {
  options.threads = 1;
  options.viewport = {400, 400};
  return Editor(finger_document(), options);
}

/// What undo must restore: the rig (exactly), the posed skin, the selection.
struct Snapshot {
  Rig rig;
  std::vector<glm::dvec3> skin;
  Selection selection;
};

inline Snapshot snapshot(const Editor& editor) {
  return {editor.state().rig(), editor.state().skin(), editor.state().selection};
}

/// Largest distance between corresponding vertices, over the finger's size (~11).
inline double skin_difference(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  if (a.size() != b.size()) return INFINITY;
  double d = 0;
  for (std::size_t v = 0; v < a.size(); ++v) d = std::max(d, glm::distance(a[v], b[v]));
  return d / 11.0;
}

/// The rig and selection exactly, the skin to 1e-12 of the finger's size (a local re-freeze
/// after an undo sums the same coordinates in another order).
inline ::testing::AssertionResult same_state(const Snapshot& expected, const Editor& editor) {
  const Snapshot actual = snapshot(editor);
  if (!(actual.rig == expected.rig)) return ::testing::AssertionFailure() << "the rigs differ";
  if (!(actual.selection == expected.selection)) return ::testing::AssertionFailure() << "the selections differ";
  const double d = skin_difference(actual.skin, expected.skin);
  if (!(d <= 1e-12)) return ::testing::AssertionFailure() << "the skins differ by " << d << " (relative)";
  return ::testing::AssertionSuccess();
}

}  // namespace handrig::editor::testing
