#include "golden_cases.h"

namespace handrig::render::testing {

std::vector<GoldenCase>& golden_cases() {
  static std::vector<GoldenCase> cases;  // filled during static initialisation, read after main starts
  return cases;
}

bool register_golden(std::string name, std::function<GoldenShot()> make) {
  golden_cases().push_back({std::move(name), std::move(make)});
  return true;
}

}  // namespace handrig::render::testing
