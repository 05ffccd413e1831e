#pragma once
// The words of one script line: split at white space, `"..."` quotes a word with spaces, `#` at
// the start of a word begins a comment; and reading them as numbers, ids and names with the
// command's usage in every message.
#include <string>
#include <vector>

namespace handrig::editor {

/// Splits a line into words; throws InputError for an unterminated quote.
std::vector<std::string> split_script_line(const std::string& line);

/// The words after a command's name, read against its usage ("pick X Y").
class ScriptArgs {
 public:
  ScriptArgs(std::vector<std::string> words, std::string usage) : words_(std::move(words)), usage_(std::move(usage)) {}

  std::size_t size() const { return words_.size(); }
  const std::string& word(std::size_t i) const;
  /// Throws the usage unless there are `min`..`max` words.
  void expect(std::size_t min, std::size_t max) const;
  void expect(std::size_t count) const { expect(count, count); }
  /// Word i as a number (finite, at most 1e12 in magnitude: dffd/number_limits.h) / an integer
  /// (a control point id, a degree).
  double number(std::size_t i) const;
  int integer(std::size_t i) const;
  /// Words from i on as integers.
  std::vector<int> integers(std::size_t from) const;
  /// InputError "usage: ..." with `problem` in front when given.
  [[noreturn]] void fail(const std::string& problem = {}) const;

 private:
  std::vector<std::string> words_;
  std::string usage_;
};

}  // namespace handrig::editor
