#include "quality/quality_poses.h"

#include <algorithm>
#include <cctype>

#include "dffd/error.h"

namespace handrig::quality {

std::string digit_of(const std::string& joint) {
  const std::size_t cut = joint.rfind('_');
  return cut == std::string::npos ? std::string() : joint.substr(0, cut);
}

std::vector<QualityPose> single_bends(const Skeleton& skeleton, const std::optional<std::string>& digit, const std::string& what) {
  const std::vector<std::string> kinds = {"pip", "mcp", "dip", "ip"};
  std::vector<QualityPose> out;
  std::vector<std::string> digits;
  for (const std::string& kind : kinds)
    for (const int j : skeleton.order()) {
      const std::string& name = skeleton.joint(j).name;
      const std::size_t cut = name.rfind('_');
      const std::string suffix = cut == std::string::npos ? name : name.substr(cut + 1);
      if (suffix != kind || !skeleton.find_dof(j, "flex")) continue;
      if (std::find(digits.begin(), digits.end(), digit_of(name)) == digits.end()) digits.push_back(digit_of(name));
      if (digit && digit_of(name) != *digit) continue;
      std::string upper = kind;
      for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      out.push_back({upper + " 90", digit_of(name), {{name, {{"flex", 90.0}}}}});
    }
  if (digit && out.empty()) {
    std::string list;
    for (const std::string& d : digits) list += (list.empty() ? "" : ", ") + (d.empty() ? std::string("(none)") : d);
    throw InputError(what + ": --digit " + *digit + ": the skeleton has no digit of that name (digits: " + list + ")");
  }
  return out;
}

}  // namespace handrig::quality
