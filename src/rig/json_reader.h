#pragma once
// Reading handrig's JSON files (DESIGN.md §4) with messages of the form
// `FILE: /json/pointer: what is wrong`, e.g. `job.json: /control_points/3/rest/1: expected a
// number, got a string`. General: it knows JSON, the `"format"`/`"version"` header and RFC 6901
// pointers, nothing about any particular file. Every failure throws handrig::InputError.
//
// nlohmann_json is a private dependency of handrig_rig: include this header only from src/rig.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <glm/glm.hpp>

namespace handrig {

/// Throws InputError `FILE: POINTER: what` (`FILE: what` for the root pointer "").
[[noreturn]] void throw_json_error(const std::string& file, const std::string& pointer, const std::string& what);

/// `pointer` extended by one object key, escaped as RFC 6901 says (`~` -> `~0`, `/` -> `~1`).
std::string json_pointer_key(const std::string& pointer, std::string_view key);
/// `pointer` extended by one array index.
std::string json_pointer_index(const std::string& pointer, std::size_t index);

/// A file's `"version": "MAJOR.MINOR"`.
struct FormatVersion {
  int major = 0;
  int minor = 0;
};

/// A parsed document and its name (defined in json_reader.cpp).
struct JsonDocument;

/// One value inside a JsonFile and its JSON pointer. A cheap view: the JsonFile must outlive it
/// (moving the JsonFile is fine). The typed accessors check the type (and finiteness of numbers)
/// and throw naming the file and the pointer.
class JsonValue {
 public:
  JsonValue(const JsonDocument& document, const nlohmann::json& value, std::string pointer);

  const std::string& pointer() const { return pointer_; }
  const std::string& file_name() const;
  /// The underlying nlohmann value, for readers that need more than the accessors below.
  const nlohmann::json& json() const { return *value_; }

  /// Throws InputError `FILE: POINTER: what`.
  [[noreturn]] void fail(const std::string& what) const;
  /// "a number", "a string", "an object", ... as in `expected X, got Y`.
  std::string type_name() const;

  bool is_null() const;
  bool is_object() const;
  bool is_array() const;
  bool is_string() const;
  bool is_number() const;

  /// Object member `key`; fails `POINTER/key: required field is missing` when absent.
  JsonValue at(std::string_view key) const;
  /// Object member `key`, or nullopt when absent or null.
  std::optional<JsonValue> find(std::string_view key) const;
  /// Checks this is an object (fails otherwise).
  const JsonValue& expect_object() const;

  /// Array elements (fails unless this is an array).
  std::vector<JsonValue> elements() const;
  /// Array elements, checking there are exactly `count`.
  std::vector<JsonValue> elements(std::size_t count) const;

  /// A finite number of magnitude at most kMaxMagnitude (dffd/number_limits.h).
  double number() const;
  /// A number in [kMinWeight, kMaxMagnitude] (dffd/number_limits.h).
  double weight() const;
  /// An integer in [min, max] (a number with a fractional part fails).
  std::int64_t integer(std::int64_t min = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t max = std::numeric_limits<std::int64_t>::max()) const;
  /// An `int` in [min, max].
  int int_in(int min, int max) const;
  std::string string() const;
  bool boolean() const;
  /// An array of exactly `count` finite numbers.
  std::vector<double> numbers(std::size_t count) const;
  /// `[x, y, z]`.
  glm::dvec3 vec3() const;

 private:
  [[noreturn]] void fail_type(const char* expected) const;

  const JsonDocument* document_;
  const nlohmann::json* value_;
  std::string pointer_;
};

/// A parsed JSON file and the name its messages use (the path as the user gave it). Files are
/// read with read_input_file (mesh/input_file.h): regular files only, at most kMaxJsonBytes.
/// Parsing rejects syntax errors (with line and column), numbers out of double range (e.g.
/// `1e999`, which would otherwise be infinite) and duplicate keys (which would silently drop a
/// value), each with the file name and, where there is one, the pointer.
class JsonFile {
 public:
  /// Reads and parses the file at `path`.
  static JsonFile read(const std::string& path);
  /// Parses `text`; `name` names it in messages.
  static JsonFile parse(std::string_view text, const std::string& name);

  JsonFile(JsonFile&&) noexcept;
  JsonFile& operator=(JsonFile&&) noexcept;
  ~JsonFile();

  const std::string& name() const;
  /// The whole document (pointer "").
  JsonValue root() const;

  /// Checks the header every handrig file starts with: the root is an object, `"format"` is
  /// `format`, and `"version"` is "MAJOR.MINOR" with MAJOR == `major` (any minor: newer minor
  /// versions only add fields, which readers ignore). Returns the version found.
  FormatVersion check_header(std::string_view format, int major) const;

 private:
  explicit JsonFile(std::unique_ptr<JsonDocument> document);

  std::unique_ptr<JsonDocument> document_;
};

}  // namespace handrig
