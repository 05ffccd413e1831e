#pragma once
// The window's dialogs as plain data: which are open and what they hold. The dialog panels draw
// them (dialogs.cpp, file_dialog.cpp); the Workspace opens and closes them.
#include <functional>
#include <optional>
#include <string>

namespace handrig::ui {

class Workspace;

/// What a chosen file is for.
enum class FilePurpose { open_rig, import_mesh, save_rig_as, export_posed_obj, export_gltf, screenshot, load_pose, save_pose };

/// The glTF export's options (handrig export's): joints a vertex, morph targets, metres or the
/// rig's centimetres.
struct GltfExportSettings {
  int influences = 4;    ///< 4 or 8
  int correctives = 32;  ///< 0 .. 1000
  bool metres = true;
};

/// The file dialog: the folder it lists and the name typed or clicked.
struct FileDialog {
  FilePurpose purpose = FilePurpose::open_rig;
  std::string folder;  ///< absolute
  std::string name;    ///< the name it starts with: a file name in `folder`, or a path
  bool confirmed = false;  ///< Enter was pressed: choose the name typed so far
};

/// "Save the changes to NAME first?" before something that would lose them.
struct UnsavedChangesQuestion {
  std::string what;                        ///< e.g. "quitting", "opening another rig"
  std::function<void(Workspace&)> then;  ///< runs after Save (when it succeeded) or Don't save
};

/// "Replace ...?" before an edit that throws away work (auto-rig over existing wrinkles): it can
/// be undone, but not noticed after the fact.
struct Confirmation {
  std::string question;                  ///< the whole question, e.g. "Auto-rig replaces ..."
  std::string yes;                       ///< the button that goes ahead, e.g. "Replace"
  std::function<void(Workspace&)> then;  ///< runs on yes
};

/// An autosave newer than the rig just opened.
struct RecoveryOffer {
  std::string rig_path;
  std::string autosave_path;
};

struct Dialogs {
  std::optional<std::string> error;  ///< a message in a modal
  std::optional<FileDialog> file;
  std::optional<UnsavedChangesQuestion> unsaved;
  std::optional<RecoveryOffer> recovery;
  std::optional<Confirmation> confirm;
  bool help = false;  ///< the keys
  bool working = false;  ///< long work runs (Workspace::work): its progress shows, edits wait
  GltfExportSettings gltf_export;  ///< File > Export glTF's options, kept between exports

  /// A modal is open: viewport input and hotkeys (but the dialog's own keys) are off.
  bool modal() const { return error || file || unsaved || recovery || confirm || working; }
};

}  // namespace handrig::ui
