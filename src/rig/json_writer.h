#pragma once
// Writing handrig's JSON files: two-space indented objects, with arrays of numbers (positions,
// axes, curve knots) kept on one line, and numbers in their shortest round-trip form, so the same
// value always gives the same bytes. nlohmann_json is private to src/rig: include only from there.
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace handrig {

/// `value` as text ending in a newline. Throws std::invalid_argument for a non-finite number
/// (writers never emit NaN or infinity: it is a bug upstream, not bad input), and InputError for
/// a string that is not valid UTF-8 (a path or name typed in another encoding).
std::string json_text(const nlohmann::ordered_json& value);

}  // namespace handrig
