#pragma once
// The quality report as JSON for scripts (`handrig quality --json OUT`):
//   {"format": "handrig-quality", "version": "1.0", "rig": "hand.rig.json", "units": "cm",
//    "vertices": V, "faces": F, "control_points": N, "hand_length": L, "methods": [...],
//    "poses": [{"kind": "PIP 90", "digit": "middle", "angles": {"middle_pip": {"flex": 90}},
//               "methods": {"DFFD ...": {measures}, ...}}, ...],
//    "worst": [{"kind": ..., "method": ..., "poses": n, measures}], "notes": [...]}
// measures: non_finite, turned_over, turned_over_away_from_creases, bent_volume_change,
// skin_volume_change (fractions), intersecting_pairs, inside_vertices (null when not measured),
// crosstalk_beyond_webs, crosstalk_webs (null when not measured), rigidity (null when no segment
// is carried), rigidity_vertex, rigidity_joint, seams_opened, seam_widest; each length also as
// `*_fraction` of the hand's length. Lengths in the rig's units.
#include <string>

#include "quality/quality_report.h"

namespace handrig::quality {

/// The report as JSON text (2-space indent, finite numbers only).
std::string report_json(const QualityReport& report);

}  // namespace handrig::quality
