#include "app/bundled_rig.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace handrig::app {

std::optional<std::string> bundled_rig() {
  namespace fs = std::filesystem;
  std::vector<fs::path> folders;
  if (const char* assets = std::getenv("HANDRIG_ASSETS"); assets && *assets) folders.emplace_back(assets);
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path bin = exe.parent_path();
    folders.push_back(bin / "assets");
    folders.push_back(bin.parent_path() / "assets");
    folders.push_back(bin.parent_path() / "share" / "handrig" / "assets");
  }
  folders.emplace_back(HANDRIG_SOURCE_ASSETS);
  for (const fs::path& folder : folders)
    if (const fs::path rig = folder / "hand.rig.json"; fs::is_regular_file(rig, error)) return rig.string();
  return std::nullopt;
}

}  // namespace handrig::app
