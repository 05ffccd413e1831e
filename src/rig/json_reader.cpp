#include "rig/json_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unordered_set>

#include <nlohmann/json.hpp>

#include "dffd/error.h"
#include "dffd/number_limits.h"
#include "mesh/input_file.h"

namespace handrig {

struct JsonDocument {
  std::string name;
  nlohmann::json root;
};

namespace {

using Json = nlohmann::json;

/// "line L, column C" (both from 1) of the character at byte offset `at`.
std::string line_and_column(std::string_view text, std::size_t at) {
  at = std::min(at, text.size());
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < at; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  return "line " + std::to_string(line) + ", column " + std::to_string(at - line_start + 1);
}

/// Where the token nlohmann stopped at begins: it reports the number of bytes read, which ends
/// with the offending token (when the token is shown as it is written).
std::size_t token_start(std::string_view text, std::size_t position, const std::string& token) {
  if (!token.empty() && position >= token.size() && position <= text.size() &&
      text.substr(position - token.size(), token.size()) == token)
    return position - token.size();
  return position > 0 ? position - 1 : 0;
}

/// nlohmann's message without its "[json.exception.parse_error.101] parse error at ...: " prefix.
std::string bare_message(const std::string& what) {
  std::string m = what;
  if (m.starts_with("[json.exception.")) {
    const std::size_t end = m.find("] ");
    if (end != std::string::npos) m = m.substr(end + 2);
  }
  if (m.starts_with("parse error")) {
    const std::size_t colon = m.find(": ");
    if (colon != std::string::npos) m = m.substr(colon + 2);
  }
  // nlohmann quotes the bytes it stopped at, which may be control bytes or broken UTF-8.
  return printable(m);
}

/// A SAX pass before building the document: finds syntax errors, numbers out of range and
/// duplicate keys, and knows the pointer of the value being read when it stops.
class Checker : public nlohmann::json_sax<Json> {
 public:
  explicit Checker(std::string_view text) : text_(text) {}

  std::string error;  ///< what is wrong (empty: the text is fine)
  std::string error_pointer;
  std::size_t error_position = 0;  ///< byte offset of the offending token
  bool has_position = false;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    stack_.emplace_back(true);
    return true;
  }
  bool key(string_t& key) override {
    Frame& frame = stack_.back();
    frame.key = key;
    if (!frame.keys.insert(key).second) {
      error_pointer = pointer();
      error = "duplicate key \"" + key + "\" (a later value would silently replace the first)";
      return false;
    }
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override {
    stack_.emplace_back(false);
    return true;
  }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) override {
    error_position = token_start(text_, position, token);
    has_position = true;
    if (e.id == 406) {  // out_of_range.406: a number overflowing double, e.g. 1e999
      error_pointer = pointer();
      error = "number " + token + " is out of range";
    } else {
      error = bare_message(e.what());
    }
    return false;
  }

 private:
  struct Frame {
    explicit Frame(bool is_object) : object(is_object) {}
    bool object;
    std::size_t index = 0;  ///< arrays: index of the element being read
    std::string key;        ///< objects: key of the member being read
    std::unordered_set<std::string> keys;
  };
  std::string_view text_;
  std::vector<Frame> stack_;

  bool value() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
    return true;
  }
  bool close() {
    stack_.pop_back();
    return value();
  }
  std::string pointer() const {
    std::string p;
    for (const Frame& f : stack_) p = f.object ? json_pointer_key(p, f.key) : json_pointer_index(p, f.index);
    return p;
  }
};

/// Parses "MAJOR.MINOR" (decimal digits only).
std::optional<FormatVersion> parse_version(const std::string& s) {
  const std::size_t dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size() || dot > 9 || s.size() - dot - 1 > 9)
    return std::nullopt;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (i != dot && (s[i] < '0' || s[i] > '9')) return std::nullopt;
  return FormatVersion{std::stoi(s.substr(0, dot)), std::stoi(s.substr(dot + 1))};
}

std::string in_quotes(std::string_view s) {
  std::string out(1, '"');
  out.append(s);
  out += '"';
  return out;
}

}  // namespace

void throw_json_error(const std::string& file, const std::string& pointer, const std::string& what) {
  throw InputError(pointer.empty() ? file + ": " + what : file + ": " + pointer + ": " + what);
}

std::string json_pointer_key(const std::string& pointer, std::string_view key) {
  std::string p = pointer + "/";
  for (char c : key) {
    if (c == '~')
      p += "~0";
    else if (c == '/')
      p += "~1";
    else
      p += c;
  }
  return p;
}

std::string json_pointer_index(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

// ---- JsonValue ----

JsonValue::JsonValue(const JsonDocument& document, const nlohmann::json& value, std::string pointer)
    : document_(&document), value_(&value), pointer_(std::move(pointer)) {}

const std::string& JsonValue::file_name() const { return document_->name; }

void JsonValue::fail(const std::string& what) const { throw_json_error(document_->name, pointer_, what); }

void JsonValue::fail_type(const char* expected) const {
  fail(std::string("expected ") + expected + ", got " + type_name());
}

std::string JsonValue::type_name() const {
  switch (value_->type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    default: return "binary data";
  }
}

bool JsonValue::is_null() const { return value_->is_null(); }
bool JsonValue::is_object() const { return value_->is_object(); }
bool JsonValue::is_array() const { return value_->is_array(); }
bool JsonValue::is_string() const { return value_->is_string(); }
bool JsonValue::is_number() const { return value_->is_number(); }

const JsonValue& JsonValue::expect_object() const {
  if (!value_->is_object()) fail_type("an object");
  return *this;
}

JsonValue JsonValue::at(std::string_view key) const {
  expect_object();
  const auto it = value_->find(key);
  if (it == value_->end())
    throw_json_error(document_->name, json_pointer_key(pointer_, key), "required field is missing");
  return JsonValue(*document_, *it, json_pointer_key(pointer_, key));
}

std::optional<JsonValue> JsonValue::find(std::string_view key) const {
  expect_object();
  const auto it = value_->find(key);
  if (it == value_->end() || it->is_null()) return std::nullopt;
  return JsonValue(*document_, *it, json_pointer_key(pointer_, key));
}

std::vector<JsonValue> JsonValue::elements() const {
  if (!value_->is_array()) fail_type("an array");
  std::vector<JsonValue> out;
  out.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i)
    out.emplace_back(*document_, (*value_)[i], json_pointer_index(pointer_, i));
  return out;
}

std::vector<JsonValue> JsonValue::elements(std::size_t count) const {
  if (!value_->is_array()) fail_type(("an array of " + std::to_string(count) + " elements").c_str());
  if (value_->size() != count)
    fail("expected " + std::to_string(count) + " elements, got " + std::to_string(value_->size()));
  return elements();
}

double JsonValue::number() const {
  if (!value_->is_number()) fail_type("a number");
  const double v = value_->get<double>();
  if (const auto problem = magnitude_problem(v)) fail("number " + value_->dump() + " is " + *problem);
  return v;
}

double JsonValue::weight() const {
  const double w = number();
  if (const auto problem = weight_problem(w)) fail(*problem + ", got " + value_->dump());
  return w;
}

std::int64_t JsonValue::integer(std::int64_t min, std::int64_t max) const {
  const bool no_min = min == std::numeric_limits<std::int64_t>::min() || min == std::numeric_limits<int>::min();
  const bool no_max = max == std::numeric_limits<std::int64_t>::max() || max == std::numeric_limits<int>::max();
  const std::string range = no_min && no_max ? "an integer"
                            : no_max         ? "an integer >= " + std::to_string(min)
                            : no_min         ? "an integer <= " + std::to_string(max)
                                             : "an integer from " + std::to_string(min) + " to " + std::to_string(max);
  if (!value_->is_number()) fail_type(range.c_str());
  std::optional<std::int64_t> v;  // the value, if it is an integer that fits in 64 bits
  if (value_->is_number_unsigned()) {
    const std::uint64_t u = value_->get<std::uint64_t>();
    if (u <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) v = static_cast<std::int64_t>(u);
  } else if (value_->is_number_integer()) {
    v = value_->get<std::int64_t>();
  } else {
    const double d = value_->get<double>();
    if (d == std::floor(d) && std::fabs(d) < 9e18) v = static_cast<std::int64_t>(d);
  }
  if (!v || *v < min || *v > max) fail("expected " + range + ", got " + value_->dump());
  return *v;
}

int JsonValue::int_in(int min, int max) const { return static_cast<int>(integer(min, max)); }

std::string JsonValue::string() const {
  if (!value_->is_string()) fail_type("a string");
  return value_->get<std::string>();
}

bool JsonValue::boolean() const {
  if (!value_->is_boolean()) fail_type("true or false");
  return value_->get<bool>();
}

std::vector<double> JsonValue::numbers(std::size_t count) const {
  const std::string what = "an array of " + std::to_string(count) + " numbers";
  if (!value_->is_array()) fail_type(what.c_str());
  if (value_->size() != count)
    fail("expected " + what + ", got " + std::to_string(value_->size()) +
         (value_->size() == 1 ? " element" : " elements"));
  std::vector<double> out;
  out.reserve(count);
  for (const JsonValue& e : elements()) out.push_back(e.number());
  return out;
}

glm::dvec3 JsonValue::vec3() const {
  const std::vector<double> v = numbers(3);
  return {v[0], v[1], v[2]};
}

// ---- JsonFile ----

JsonFile::JsonFile(std::unique_ptr<JsonDocument> document) : document_(std::move(document)) {}
JsonFile::JsonFile(JsonFile&&) noexcept = default;
JsonFile& JsonFile::operator=(JsonFile&&) noexcept = default;
JsonFile::~JsonFile() = default;

JsonFile JsonFile::read(const std::string& path) { return parse(read_input_file(path, kMaxJsonBytes), path); }

JsonFile JsonFile::parse(std::string_view text, const std::string& name) {
  Checker checker(text);
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (!Json::sax_parse(begin, end, &checker) || !checker.error.empty()) {
    const std::string& where = checker.error_pointer;
    if (checker.has_position) {
      const std::string at = line_and_column(text, checker.error_position);
      throw_json_error(name, where, where.empty() ? at + ": " + checker.error : checker.error + " (" + at + ")");
    }
    throw_json_error(name, where, checker.error.empty() ? "invalid JSON" : checker.error);
  }
  try {
    return JsonFile(std::make_unique<JsonDocument>(JsonDocument{name, Json::parse(begin, end)}));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name + ": " + bare_message(e.what()));
  }
}

const std::string& JsonFile::name() const { return document_->name; }

JsonValue JsonFile::root() const { return JsonValue(*document_, document_->root, ""); }

FormatVersion JsonFile::check_header(std::string_view format, int major) const {
  const JsonValue top = root();
  if (!top.is_object()) top.fail("expected a JSON object at the top level, got " + top.type_name());
  const JsonValue format_value = top.at("format");
  const std::string found = format_value.string();
  if (found != format)
    format_value.fail("expected " + in_quotes(format) + ", got " + in_quotes(found) + " (this is not a " +
                      std::string(format) + " file)");
  const JsonValue version_value = top.at("version");
  const std::string text = version_value.string();
  const std::optional<FormatVersion> version = parse_version(text);
  if (!version)
    version_value.fail("expected \"MAJOR.MINOR\" such as \"" + std::to_string(major) + ".0\", got " + in_quotes(text));
  if (version->major != major)
    version_value.fail("version " + text + " is not supported: this handrig reads " + std::string(format) +
                       " version " + std::to_string(major) + ".x");
  return *version;
}

}  // namespace handrig
