#pragma once
// The quality report as a Markdown table for the terminal (and the README): a heading naming the
// rig, then per kind of pose and method the worst over the digits; lengths in the rig's units and
// as a percentage of the hand's length.
#include <string>

#include "quality/quality_report.h"

namespace handrig::quality {

/// The heading line and the table, '\n'-terminated.
std::string report_table(const QualityReport& report);

}  // namespace handrig::quality
