// Fuzz target: the script runner on the finger rig (a fresh editor per input). Inputs that name
// `save` or `screenshot` are skipped: a fuzzer must not write files wherever a mutation points.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "dffd/error.h"
#include "editor/document_files.h"
#include "editor/editor.h"
#include "editor/script_runner.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace handrig;
  static const editor::RigDocument document = editor::open_document((fuzz::work_folder() / "finger.rig.json").string());
  const std::string script = fuzz::text_of(data, size);
  if (script.find("save") != std::string::npos || script.find("screenshot") != std::string::npos) return 0;
  editor::EditorOptions options;
  options.threads = 1;
  options.viewport = {200, 200};
  options.autosave_delay_seconds = 1e9;  // never: the fuzzer writes no files
  editor::Editor editor(document, options);
  std::ostringstream out;
  try {
    editor::ScriptRunner runner(editor, out, fuzz::work_folder().string(), nullptr);
    runner.run(script, "fuzz.txt");
  } catch (const InputError&) {
  }
  return 0;
}
