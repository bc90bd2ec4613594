// Guides, rings and retraction devices in the summary `wiresim run` prints and in report.md,
// report.json and report.html: per attachment the slip range and the largest normal force, for a
// retraction device its stroke and pull ranges, and the times it spent at a stop (the end of a
// guide's travel or of a device's stroke).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "reports/documents.h"

namespace wiresim::reports {

// "  sliding attachments over the motion:" and per attachment one line, e.g.
// "    ring 'r' on 'c'     slip -12.3 ... 45.6 mm, max normal force 3.2 N (step 40, t = 2.000 s)",
// for a retraction device "..., stroke 120 ... 300 mm (limits 50 ... 500 mm), pull 5.1 ... 8.8
// N", then one "  event              <stop>" line per stretch at a stop. "" without any.
[[nodiscard]] std::string sliding_summary(const Report& report);

// report.json "sliding": one object per attachment (cable, attachment, type, the extremes with
// step and time, the stroke limits and the stops); an empty array without any.
[[nodiscard]] nlohmann::json sliding_json(const Report& report);

// The table of report.md (attachment, max |slip|, slip range, max normal force, stroke range and
// limits, pull range, time at stops) and the events; "" without any.
[[nodiscard]] std::string sliding_markdown(const Report& report);

// The same for report.html with a plot per attachment over the motion (slip; for a retraction
// device also the stroke with its limits as horizontal lines, and the pull); "" without any.
[[nodiscard]] std::string sliding_html(const Report& report);

}  // namespace wiresim::reports
