// The report documents of a run: report.json (schema "wiresim.report/1"), report.md (CI
// summaries), junit.xml (one test case per limit and cable) and report.html (one self-contained
// file for design reviews).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "job/job.h"
#include "reports/compare.h"
#include "reports/key_frames.h"
#include "reports/limit_checks.h"
#include "reports/metrics.h"
#include "reports/sliding_metrics.h"
#include "sim/run.h"

namespace wiresim::reports {

struct Report {
  const Job& job;
  const RunResult& result;
  std::vector<CableMetrics> metrics;
  std::vector<LimitCheck> checks;
  std::vector<SlidingMetrics> sliding;  // guides, rings, retraction devices (none: empty)
};

[[nodiscard]] Report make_report(const Job& job, const RunResult& result);
// A Report refers to its job and result: temporaries would dangle.
Report make_report(const Job&& job, const RunResult& result) = delete;
Report make_report(const Job& job, const RunResult&& result) = delete;
Report make_report(const Job&& job, const RunResult&& result) = delete;

// A reference run for the report (`wiresim run --baseline DIR`): the comparison with it, or why
// there is none.
struct Baseline {
  std::string dir;
  std::optional<RunComparison> comparison;
  std::string error;  // set when the runs cannot be compared
};

// Compares the finished run in run_dir (its results.json, report.json and job.json written) with
// the one in baseline_dir. Cables of one run only are listed, not an error. Never throws for
// files that cannot be compared: that is Baseline::error.
[[nodiscard]] Baseline make_baseline(const std::filesystem::path& baseline_dir,
                                     const std::filesystem::path& run_dir);

[[nodiscard]] nlohmann::json report_json(const Report& report);
[[nodiscard]] std::string report_markdown(const Report& report);
[[nodiscard]] std::string junit_xml(const Report& report);
// key_frame_png: PNG bytes to embed (the contact sheet), may be empty. baseline: a reference run
// (`wiresim run --baseline DIR`): its changes as a section, its curves dashed in the plots.
// key_frames: shown large after the contact sheet (reports/key_frames.h); viewer: viewer.html
// was written beside the report (render/viewer.h), which it then links, the key frames too.
[[nodiscard]] std::string report_html(const Report& report, const std::string& key_frame_png,
                                      const Baseline* baseline = nullptr,
                                      const std::vector<KeyFrame>& key_frames = {},
                                      bool viewer = false);

// One line per check for the terminal, e.g.
// "FAIL cable 'x' min_bend_radius: 0.062 m < 0.4 m at step 576, t = 28.56 s, s = 2.31 m".
[[nodiscard]] std::string describe(const LimitCheck& check);

}  // namespace wiresim::reports
