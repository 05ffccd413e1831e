#pragma once
// Shared by the fuzz targets (tests/fuzz/fuzz_*.cpp): a private folder for the files a target
// writes (the input under the name a reader expects, beside copies of the fixture meshes that
// rig and job files name), and the test data.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace handrig::fuzz {

inline const std::string kData = std::string(HANDRIG_SOURCE_DIR) + "/tests/data/";

/// A folder of this process's own under the temporary folder, with finger.obj and cube.obj (the
/// meshes the fixture rigs and jobs name) and finger.rig.json copied in. Removed at exit.
inline const std::filesystem::path& work_folder() {
  static const std::filesystem::path folder = [] {
    namespace fs = std::filesystem;
    const fs::path f = fs::temp_directory_path() / ("handrig-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(f);
    fs::copy_file(kData + "rigs/finger.obj", f / "finger.obj", fs::copy_options::overwrite_existing);
    fs::copy_file(kData + "jobs/cube.obj", f / "cube.obj", fs::copy_options::overwrite_existing);
    fs::copy_file(kData + "rigs/finger.rig.json", f / "finger.rig.json", fs::copy_options::overwrite_existing);
    static struct Remover {
      fs::path path;
      ~Remover() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
      }
    } remover{f};
    return f;
  }();
  return folder;
}

/// Writes `data` to `name` in the work folder; returns its path.
inline std::string input_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (work_folder() / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::string text_of(const std::uint8_t* data, std::size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

}  // namespace handrig::fuzz
