#include "progress_lines.h"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

namespace handrig::cli_test {

std::vector<ProgressLine> progress_lines(const std::string& err, const std::string& label) {
  const std::regex form("\\[([#.]{30})\\] (?: *(\\d+)/(\\d+) )? *(\\d+)%(?: (.*))? \\d+\\.\\d s");
  std::vector<ProgressLine> lines;
  std::istringstream in(err);
  for (std::string text; std::getline(in, text);) {
    if (!text.starts_with(label + " [")) continue;
    std::smatch m;
    const std::string rest = text.substr(label.size() + 1);
    if (!std::regex_match(rest, m, form)) {
      ADD_FAILURE() << "not a progress line: \"" << text << "\"";
      continue;
    }
    ProgressLine line;
    line.filled = static_cast<int>(m[1].str().find('.') == std::string::npos ? 30 : m[1].str().find('.'));
    if (m[2].matched) line.done = std::stol(m[2]), line.total = std::stol(m[3]);
    line.percent = std::stoi(m[4]);
    line.stage = m[5].matched ? m[5].str() : "";
    lines.push_back(line);
  }
  return lines;
}

void expect_log_progress(const std::vector<ProgressLine>& lines) {
  ASSERT_FALSE(lines.empty()) << "no progress line";
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const ProgressLine &a = lines[k - 1], &b = lines[k];
    EXPECT_TRUE(b.stage != a.stage || b.percent / 10 > a.percent / 10 || b.percent == 100)
        << "line " << k << " (" << b.percent << "% " << b.stage << ") repeats line " << k - 1 << " (" << a.percent << "% " << a.stage << ")";
    EXPECT_GE(b.percent, a.percent) << "line " << k;
  }
  EXPECT_EQ(lines.back().percent, 100);
  EXPECT_EQ(lines.back().filled, 30);
  if (lines.back().total >= 0) {
    EXPECT_EQ(lines.back().done, lines.back().total);
  }
}

}  // namespace handrig::cli_test
