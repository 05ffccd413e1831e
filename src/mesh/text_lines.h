#pragma once
// Internal to src/mesh: the line reader shared by the OBJ and OFF parsers.
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <glm/glm.hpp>

#include "dffd/number_limits.h"
#include "mesh/mesh_io_detail.h"

namespace handrig::mesh_io_detail {

/// A text file read line by line, '#' comments removed, with exact (double) numbers and messages
/// that name the file and the line.
class TextLines {
 public:
  TextLines(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  /// Moves to the next line that has tokens; false at the end of the file.
  bool next() {
    while (pos_ <= text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string_view line = std::string_view(text_).substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      line = line.substr(0, line.find('#'));
      tokens_.clear();
      const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
      for (std::size_t i = 0; i < line.size();) {
        while (i < line.size() && blank(line[i])) ++i;
        std::size_t j = i;
        while (j < line.size() && !blank(line[j])) ++j;
        if (j > i) tokens_.push_back(line.substr(i, j - i));
        i = j;
      }
      if (!tokens_.empty()) return true;
    }
    return false;
  }

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  int line() const { return line_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail_here(const std::string& what) const {
    fail(path_, "line " + std::to_string(line_) + ": " + what);
  }

  /// A decimal number (no hex floats) that keeps the rule of dffd/number_limits.h: finite, at most
  /// 1e12 in magnitude. Denormals and numbers that underflow read as the nearest double.
  double number(std::string_view token) const { return parse_number(token, [&](const std::string& m) { fail_here(m); }); }

  /// The number in `token`, or `fail` called with what is wrong (it must not return).
  template <class Fail>
  static double parse_number(std::string_view token, Fail fail) {
    std::string_view digits = token;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value, std::chars_format::general);
    const bool whole = end == digits.data() + digits.size();
    if (ec == std::errc::result_out_of_range && whole) {
      const bool underflow = digits.find_first_of("eE") != std::string_view::npos &&
                             digits.find("-", digits.find_first_of("eE")) != std::string_view::npos;
      if (!underflow) fail("number '" + std::string(token) + "' is out of range");
      value = std::strtod(std::string(digits).c_str(), nullptr);  // the denormal, or a signed zero
    } else if (ec != std::errc() || !whole) {
      fail("'" + std::string(token) + "' is not a number");
    }
    if (!std::isfinite(value)) fail("non-finite number '" + std::string(token) + "'");
    if (magnitude_problem(value))
      fail("number '" + std::string(token) + "' is out of range: coordinates must be at most 1e12 in magnitude");
    return value;
  }

  glm::dvec3 point(std::size_t first) const {
    return {number(tokens_[first]), number(tokens_[first + 1]), number(tokens_[first + 2])};
  }

  /// An integer in the range of int; `what` names it in the message otherwise.
  long long integer(std::string_view token, std::string_view what) const {
    long long value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || value > INT32_MAX || value < INT32_MIN)
      fail_here("bad " + std::string(what) + " '" + std::string(token) + "'");
    return value;
  }

  /// Fails when `corners` (0-based, as stored) repeats a vertex; `shown` is added for messages.
  void check_distinct(const std::vector<int>& corners, int shown) const {
    if (const auto twice = repeated_corner(corners)) fail_here("the face uses vertex " + std::to_string(*twice + shown) + " twice");
  }

 private:
  const std::string& path_;
  const std::string& text_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::vector<std::string_view> tokens_;
};

}  // namespace handrig::mesh_io_detail
