#include "quality/report_table.h"

#include <cstdio>

namespace handrig::quality {
namespace {

std::string format(const char* pattern, auto... values) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

}  // namespace

std::string report_table(const QualityReport& r) {
  const std::string u = r.units.empty() ? "cm" : r.units;
  const auto length = [&](double d) { return format("%.4f %s (%.3f%%)", d, u.c_str(), 100 * d / r.hand_length); };
  std::string out = format("%s: %zu vertices, %zu triangles, %zu control points; hand length %.4g %s.\n\n", r.rig.c_str(), r.vertices,
                           r.faces, r.control_points, r.hand_length, u.c_str());
  out +=
      "| pose | method | non-finite | faces turned over | of them away from creases | bent-segment volume vs rest | skin volume vs "
      "rest | self-intersecting pairs | vertices inside the skin | crosstalk: other digits beyond their webs; in the webs | rigidity: "
      "carried segments off their rigid motion | seams opened |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const WorstRow& row : worst_rows(r)) {
    const PoseMeasures& m = row.worst;
    std::string pose = row.kind;
    if (row.poses > 1) pose += format(" (worst of %d digits)", row.poses);
    std::string flips = format("%d (%.2f%%)", m.turned_over, 100.0 * m.turned_over / static_cast<double>(r.faces));
    if (row.poses > 1 && !row.worst_flips_digit.empty()) flips += " " + row.worst_flips_digit;
    const std::string crosstalk = m.crosstalk_measured ? length(m.crosstalk_beyond_webs) + "; " + length(m.crosstalk_webs) : "—";
    const std::string rigidity = m.rigidity.vertex >= 0 ? length(m.rigidity.distance) : "—";
    const std::string seams = m.seams.copies ? format("%d, up to %.4f %s", m.seams.copies, m.seams.widest, u.c_str()) : "0";
    const auto count = [](long n) { return n < 0 ? std::string("—") : std::to_string(n); };
    out += "| " + pose + " | " + row.method + " | " + std::to_string(m.non_finite) + " | " + flips + " | " +
           std::to_string(m.turned_over_away) + " | " + format("%+.1f%%", 100 * m.bent_volume) + " | " +
           format("%+.1f%%", 100 * m.skin_volume) + " | " + count(m.intersecting_pairs) + " | " + count(m.inside_vertices) + " | " +
           crosstalk + " | " + rigidity + " | " + seams + " |\n";
  }
  return out;
}

}  // namespace handrig::quality
