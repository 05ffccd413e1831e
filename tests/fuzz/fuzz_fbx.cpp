// Fuzz target: the FBX import (through Assimp) and the hand import on top of it:
// the file's skeleton mapped onto the hand's joints, or the default skeleton fitted, and the checks.
#include <cstddef>
#include <cstdint>

#include "dffd/error.h"
#include "exchange/hand_import.h"
#include "exchange/mesh_formats.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace handrig;
  static const bool registered = (exchange::register_exchange_formats(), true);
  (void)registered;
  try {
    exchange::import_hand(fuzz::input_file("fuzz.fbx", data, size), {});
  } catch (const InputError&) {
  }
  return 0;
}
