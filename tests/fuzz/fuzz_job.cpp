// Fuzz target: the DFFD job reader, and the job run on its mesh (`handrig deform`).
#include <cstddef>
#include <cstdint>

#include "dffd/error.h"
#include "fuzz_support.h"
#include "rig/dffd_job.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace handrig;
  try {
    const DffdJob job = read_dffd_job(fuzz::input_file("fuzz.job.json", data, size));
    if (job.controls.size() > 2000) return 0;  // keep each run short
    run_dffd_job(job);
  } catch (const InputError&) {
  }
  return 0;
}
