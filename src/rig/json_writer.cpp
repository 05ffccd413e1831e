#include "rig/json_writer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "dffd/error.h"

namespace handrig {
namespace {

using Json = nlohmann::ordered_json;

/// Arrays whose elements are all scalars or arrays of scalars are written on one line.
bool is_flat(const Json& value) {
  if (!value.is_array()) return !value.is_object();
  for (const Json& e : value)
    if (e.is_object() || (e.is_array() && !std::all_of(e.begin(), e.end(), [](const Json& x) { return x.is_primitive(); })))
      return false;
  return true;
}

/// `value.dump()`; a string that is not UTF-8 (nlohmann's type_error 316) is bad input, not a bug:
/// it comes from a path or a name the user typed in another encoding.
std::string dump(const Json& value) {
  try {
    return value.dump();
  } catch (const nlohmann::json::type_error&) {
    std::string shown = value.is_string() ? value.get<std::string>() : "";
    for (char& c : shown)
      if (static_cast<unsigned char>(c) >= 0x80 || static_cast<unsigned char>(c) < 0x20) c = '?';
    throw InputError("the text \"" + shown + "\" is not valid UTF-8, which a JSON file must be: rename the file, folder or item");
  }
}

void write(const Json& value, int indent, std::string& out) {
  if (value.is_number_float() && !std::isfinite(value.get<double>()))
    throw std::invalid_argument("json_text: a non-finite number cannot be written");
  if (value.is_object()) {
    if (value.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out.append(indent + 2, ' ');
      out += dump(Json(it.key()));
      out += ": ";
      write(it.value(), indent + 2, out);
    }
    out += "\n";
    out.append(indent, ' ');
    out += "}";
  } else if (value.is_array() && !is_flat(value)) {
    out += "[\n";
    for (std::size_t k = 0; k < value.size(); ++k) {
      if (k) out += ",\n";
      out.append(indent + 2, ' ');
      write(value[k], indent + 2, out);
    }
    out += "\n";
    out.append(indent, ' ');
    out += "]";
  } else if (value.is_array()) {
    out += "[";
    for (std::size_t k = 0; k < value.size(); ++k) {
      if (k) out += ", ";
      write(value[k], indent, out);
    }
    out += "]";
  } else {
    out += dump(value);
  }
}

}  // namespace

std::string json_text(const nlohmann::ordered_json& value) {
  std::string out;
  write(value, 0, out);
  out += "\n";
  return out;
}

}  // namespace handrig
