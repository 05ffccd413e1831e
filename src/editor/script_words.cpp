#include "editor/script_words.h"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

#include "dffd/error.h"
#include "dffd/number_limits.h"

namespace handrig::editor {

std::vector<std::string> split_script_line(const std::string& line) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    if (std::isspace(static_cast<unsigned char>(line[i]))) {
      ++i;
      continue;
    }
    if (line[i] == '#') break;
    std::string word;
    if (line[i] == '"') {
      const std::size_t end = line.find('"', i + 1);
      if (end == std::string::npos) throw InputError("a quote \" is not closed");
      word = line.substr(i + 1, end - i - 1);
      i = end + 1;
    } else {
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) word += line[i++];
    }
    words.push_back(word);
  }
  return words;
}

const std::string& ScriptArgs::word(std::size_t i) const {
  if (i >= words_.size()) fail();
  return words_[i];
}

void ScriptArgs::expect(std::size_t min, std::size_t max) const {
  if (words_.size() < min || words_.size() > max) fail();
}

double ScriptArgs::number(std::size_t i) const {
  const std::string& w = word(i);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(w.c_str(), &end);
  const bool underflow = errno == ERANGE && std::fabs(value) <= 1;  // a denormal or zero: a number all the same
  if (w.empty() || *end != '\0' || (errno == ERANGE && !underflow) || std::isnan(value) || std::isinf(value)) {
    if (!w.empty() && *end == '\0') fail("\"" + w + "\" is out of range: numbers must be finite, at most 1e12 in magnitude");
    fail("\"" + w + "\" is not a number");
  }
  if (magnitude_problem(value)) fail("\"" + w + "\" is out of range: numbers must be finite, at most 1e12 in magnitude");
  return value;
}

int ScriptArgs::integer(std::size_t i) const {
  const std::string& w = word(i);
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(w.c_str(), &end, 10);
  if (w.empty() || *end != '\0' || errno == ERANGE || value < INT_MIN || value > INT_MAX) fail("\"" + w + "\" is not a whole number");
  return static_cast<int>(value);
}

std::vector<int> ScriptArgs::integers(std::size_t from) const {
  std::vector<int> out;
  for (std::size_t i = from; i < words_.size(); ++i) out.push_back(integer(i));
  return out;
}

void ScriptArgs::fail(const std::string& problem) const {
  throw InputError((problem.empty() ? "" : problem + "; ") + "usage: " + usage_);
}

}  // namespace handrig::editor
