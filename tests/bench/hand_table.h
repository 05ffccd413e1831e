#pragma once
// A console reporter that also keeps the hand benchmarks' results (bench_hand.cpp) and, at the end,
// writes a markdown table of each cost at each vertex count and how it grows with the count: the
// README's scaling table.
#include <benchmark/benchmark.h>

#include <map>
#include <ostream>
#include <string>

namespace handrig::bench {

class HandTableReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;
  /// The table: one row per measurement, one column per resolution run, then the growth exponent
  /// k in cost ~ vertices^k between the first and the last resolution.
  void write_table(std::ostream& out) const;

 private:
  struct Result {
    double ms = 0;
    std::map<std::string, double> counters;
  };
  std::map<int, std::map<std::string, Result>> results_;  // resolution -> measurement -> result
};

}  // namespace handrig::bench
