#include "rig/pose_file.h"

#include <nlohmann/json.hpp>

#include "mesh/atomic_file.h"
#include "rig/json_reader.h"
#include "rig/json_writer.h"
#include "rig/rig_json.h"

namespace handrig {
namespace {

constexpr const char* kFormat = "handrig-pose";

PoseAngles pose_from_file(const JsonFile& file, const Skeleton& skeleton) {
  file.check_header(kFormat, 1);
  return read_pose_angles(file.root().at("pose"), skeleton);
}

}  // namespace

PoseAngles read_pose(const std::string& path, const Skeleton& skeleton) {
  return pose_from_file(JsonFile::read(path), skeleton);
}

PoseAngles parse_pose(const std::string& text, const std::string& name, const Skeleton& skeleton) {
  return pose_from_file(JsonFile::parse(text, name), skeleton);
}

std::string pose_text(const PoseAngles& pose) {
  return json_text(nlohmann::ordered_json{{"format", kFormat}, {"version", "1.0"}, {"pose", pose_json(pose)}});
}

void save_pose(const std::string& path, const PoseAngles& pose) {
  save_with_backup(path, text_to_save(path, [&] { return pose_text(pose); }));
}

}  // namespace handrig
