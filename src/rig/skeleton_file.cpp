#include "rig/skeleton_file.h"

#include <nlohmann/json.hpp>

#include "mesh/atomic_file.h"
#include "rig/json_reader.h"
#include "rig/json_writer.h"
#include "rig/rig_json.h"

namespace handrig {
namespace {

constexpr const char* kFormat = "handrig-skeleton";

Skeleton skeleton_from_file(const JsonFile& file) {
  file.check_header(kFormat, 1);
  return read_joints(file.root().at("joints"));
}

}  // namespace

Skeleton read_skeleton(const std::string& path) { return skeleton_from_file(JsonFile::read(path)); }

Skeleton parse_skeleton(const std::string& text, const std::string& name) {
  return skeleton_from_file(JsonFile::parse(text, name));
}

std::string skeleton_text(const Skeleton& skeleton) {
  return json_text(nlohmann::ordered_json{{"format", kFormat}, {"version", "1.0"}, {"joints", joints_json(skeleton)}});
}

void save_skeleton(const std::string& path, const Skeleton& skeleton) {
  save_with_backup(path, text_to_save(path, [&] { return skeleton_text(skeleton); }));
}

}  // namespace handrig
