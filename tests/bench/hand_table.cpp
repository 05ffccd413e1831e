#include "bench/hand_table.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

namespace handrig::bench {
namespace {

std::string format(const char* f, double x) {
  char text[64];
  std::snprintf(text, sizeof text, f, x);
  return text;
}

}  // namespace

void HandTableReporter::ReportRuns(const std::vector<Run>& runs) {
  for (const Run& run : runs) {
    const std::string name = run.benchmark_name();
    if (run.run_type == Run::RT_Aggregate || run.error_occurred || !name.starts_with("hand")) continue;
    const std::size_t slash = name.find('/');
    if (slash == std::string::npos) continue;
    const int resolution = std::stoi(name.substr(4, slash - 4));
    const std::size_t end = name.find('/', slash + 1);
    Result& r = results_[resolution][name.substr(slash + 1, end - slash - 1)];
    r.ms = run.GetAdjustedRealTime() * benchmark::GetTimeUnitMultiplier(benchmark::kMillisecond) /
           benchmark::GetTimeUnitMultiplier(run.time_unit);
    for (const auto& [key, counter] : run.counters) r.counters[key] = counter.value;
  }
  ConsoleReporter::ReportRuns(runs);
}

void HandTableReporter::write_table(std::ostream& out) const {
  if (results_.empty()) return;
  std::vector<int> columns;
  std::vector<double> vertices;
  for (const auto& [resolution, measured] : results_) {
    double n = 0;
    for (const auto& [name, r] : measured)
      if (r.counters.count("vertices")) n = r.counters.at("vertices");
    columns.push_back(resolution);
    vertices.push_back(n);
  }
  auto value = [&](int resolution, const std::string& name, const std::string& counter) -> double {
    const auto& measured = results_.at(resolution);
    const auto it = measured.find(name);
    if (it == measured.end()) return NAN;
    if (counter.empty()) return it->second.ms;
    const auto c = it->second.counters.find(counter);
    return c == it->second.counters.end() ? NAN : c->second;
  };
  out << "| cost |";
  for (std::size_t c = 0; c < columns.size(); ++c) out << " " << format("%.0f", vertices[c]) << " vertices |";
  out << " growth: k in cost ~ vertices^k |\n|---|";
  for (std::size_t c = 0; c <= columns.size(); ++c) out << "---|";
  out << "\n";
  struct Line {
    const char* label;
    std::function<double(int)> of;
    const char* unit;
  };
  auto ms = [&](const char* name) { return [&, name](int r) { return value(r, name, ""); }; };
  auto ratio = [&](const char* a, const char* b) { return [&, a, b](int r) { return value(r, a, "") / value(r, b, ""); }; };
  const std::vector<Line> lines = {
      {"freeze, degree 3 (ms)", ms("freeze"), "%.0f"},
      {"deform, LBS 4 influences (ms)", ms("deform_lbs"), "%.2f"},
      {"deform, degree 1 (ms)", ms("deform_d1"), "%.2f"},
      {"deform, degree 3 (ms)", ms("deform_d3"), "%.2f"},
      {"degree 3 / LBS", ratio("deform_d3", "deform_lbs"), "%.2f"},
      {"local re-freeze, one point inserted (ms)", ms("refreeze_local"), "%.2f"},
      {"full freeze / local re-freeze", ratio("freeze", "refreeze_local"), "%.0f"},
      {"vertex normals, all (ms)", ms("normals_full"), "%.2f"},
      {"vertex normals, where moved (ms)", ms("normals_incremental"), "%.2f"},
      {"frozen bytes per vertex", [&](int r) { return value(r, "freeze", "bytes_per_vertex"); }, "%.0f"},
      {"natural neighbours per vertex", [&](int r) { return value(r, "freeze", "neighbours"); }, "%.1f"},
  };
  const bool growth = columns.size() > 1 && vertices.front() > 0 && vertices.back() > vertices.front();
  for (const Line& line : lines) {
    out << "| " << line.label << " |";
    for (int r : columns) {
      const double x = line.of(r);
      out << " " << (std::isfinite(x) ? format(line.unit, x) : std::string("-")) << " |";
    }
    const double a = line.of(columns.front()), b = line.of(columns.back());
    const bool cost = std::string(line.unit) != "%.1f" && std::string(line.label).find('/') == std::string::npos;
    if (growth && cost && a > 0 && b > 0 && std::isfinite(a) && std::isfinite(b))
      out << " " << format("%.2f", std::log(b / a) / std::log(vertices.back() / vertices.front())) << " |\n";
    else
      out << " |\n";
  }
}

}  // namespace handrig::bench
