// Fuzz target: the OFF reader (parse_mesh, the path read_mesh takes after reading the file).
#include <cstddef>
#include <cstdint>
#include <string>

#include "dffd/error.h"
#include "mesh/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    handrig::parse_mesh(std::string(reinterpret_cast<const char*>(data), size), ".off", "fuzz.off");
  } catch (const handrig::InputError&) {
  }
  return 0;
}
