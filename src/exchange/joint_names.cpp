#include "exchange/joint_names.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "dffd/error.h"

namespace handrig::exchange {
namespace {

/// Lower-case words: split at non-alphanumerics, at lower->upper case changes and between letters
/// and digits; a namespace before the last ':' dropped.
std::vector<std::string> words_of(std::string name) {
  if (const auto colon = name.find_last_of(':'); colon != std::string::npos) name = name.substr(colon + 1);
  std::vector<std::string> words;
  std::string word;
  const auto flush = [&] {
    if (!word.empty()) words.push_back(word);
    word.clear();
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = name[i];
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    if (!word.empty()) {
      const unsigned char prev = name[i - 1];
      const bool case_change = std::islower(prev) && std::isupper(c);
      const bool kind_change = std::isdigit(prev) != std::isdigit(c);
      if (case_change || kind_change) flush();
    }
    word += static_cast<char>(std::tolower(c));
  }
  flush();
  return words;
}

bool has(const std::vector<std::string>& words, std::initializer_list<const char*> any) {
  for (const char* w : any)
    if (std::find(words.begin(), words.end(), w) != words.end()) return true;
  return false;
}

}  // namespace

bool is_hand_joint_name(const std::string& name) {
  static const std::vector<std::string> kNames{
      "wrist",      "index_cmc",  "index_mcp",  "index_pip",  "index_dip",  "index_tip",  "middle_cmc",
      "middle_mcp", "middle_pip", "middle_dip", "middle_tip", "ring_cmc",   "ring_mcp",   "ring_pip",
      "ring_dip",   "ring_tip",   "pinky_cmc",  "pinky_mcp",  "pinky_pip",  "pinky_dip",  "pinky_tip",
      "thumb_cmc",  "thumb_mcp",  "thumb_ip",   "thumb_tip"};
  return std::find(kNames.begin(), kNames.end(), name) != kNames.end();
}

std::optional<MappedName> map_joint_name(const std::string& name) {
  std::vector<std::string> words = words_of(name);
  std::erase_if(words, [](const std::string& w) { return w == "def" || w == "org" || w == "mch" || w == "xr" || w == "ext" || w == "joint"; });
  if (words.empty()) return std::nullopt;
  if (has(words, {"arm", "forearm", "elbow", "shoulder", "upperarm", "lowerarm", "ik", "pole", "target", "twist"})) return std::nullopt;

  MappedName out;
  if (has(words, {"r", "right", "rt"})) out.side = Side::Right;
  else if (has(words, {"l", "left", "lf", "lt"})) out.side = Side::Left;

  std::string digit;
  if (has(words, {"thumb", "pollex"})) digit = "thumb";
  else if (has(words, {"index", "pointer"})) digit = "index";
  else if (has(words, {"middle"})) digit = "middle";
  else if (has(words, {"ring"})) digit = "ring";
  else if (has(words, {"pinky", "little", "pinkie", "small"})) digit = "pinky";

  int number = 0;
  for (const std::string& w : words)
    if (std::isdigit(static_cast<unsigned char>(w[0])) && w.size() <= 2) number = std::stoi(w);

  if (digit.empty()) {
    if (has(words, {"palm"}) && number >= 1 && number <= 4) {  // Rigify's metacarpals
      static const char* kFingers[] = {"index", "middle", "ring", "pinky"};
      out.joint = std::string(kFingers[number - 1]) + "_cmc";
      return out;
    }
    if (has(words, {"wrist", "hand"}) && !has(words, {"palm"})) {
      out.joint = "wrist";
      return out;
    }
    return std::nullopt;
  }
  const bool thumb = digit == "thumb";
  std::string segment;
  if (has(words, {"tip", "end", "nub", "top"})) segment = "tip";
  else if (has(words, {"metacarpal"})) segment = "cmc";
  else if (has(words, {"proximal"})) segment = "mcp";
  else if (has(words, {"intermediate"})) segment = thumb ? "" : "pip";
  else if (has(words, {"distal"})) segment = thumb ? "ip" : "dip";
  else if (number >= 1 && number <= 4) {
    static const char* kFinger[] = {"mcp", "pip", "dip", "tip"};
    static const char* kThumb[] = {"cmc", "mcp", "ip", "tip"};
    segment = thumb ? kThumb[number - 1] : kFinger[number - 1];
  }
  if (segment.empty()) return std::nullopt;
  out.joint = digit + "_" + segment;
  return out;
}

std::map<std::string, std::string> read_joint_map(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  const auto fail = [&](const std::string& pointer, const std::string& what) { throw InputError(path + ": " + pointer + ": " + what); };
  if (!json.is_object()) fail("", "a joint map is a JSON object");
  if (!json.contains("format") || json["format"] != "handrig-joint-map") fail("/format", "must be \"handrig-joint-map\"");
  if (!json.contains("version") || !json["version"].is_string() || !json["version"].get<std::string>().starts_with("1."))
    fail("/version", "must be \"1.x\"");
  if (!json.contains("joints") || !json["joints"].is_object()) fail("/joints", "must be an object of file name -> hand joint name");
  std::map<std::string, std::string> map;
  for (const auto& [key, value] : json["joints"].items()) {
    const std::string pointer = "/joints/" + key;
    if (!value.is_string()) fail(pointer, "must be a string");
    const std::string target = value.get<std::string>();
    if (!is_hand_joint_name(target)) fail(pointer, "\"" + target + "\" is not a joint of the default hand (wrist, index_mcp, ..., thumb_ip, or a tip: index_tip, ...)");
    map[key] = target;
  }
  return map;
}

}  // namespace handrig::exchange
