// The interactive viewer of a run (render.viewer, DIR/viewer.html): one self-contained web page
// that shows the run in 3-D in a browser from a file:// URL, without server or network. It holds
// three.js (vendored, render/viewer/three/) and the run's geometry as a glTF 2.0 binary, base64
// in the page: the bodies once, the moving ones posed per step by a step animation, the cables
// per step as line strips through their Hermite curves with the section values as vertex
// attributes, and the worst point of each violated limit. Written from the results alone.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/results_json.h"

namespace wiresim::render {

// The worst point of a violated limit, as the report judges it (reports/limit_checks.h).
struct ViewerMarker {
  int cable = 0;      // index into results.cables
  std::string limit;  // "min_bend_radius", ...
  std::string unit;   // SI unit of value and limit_value
  double value = 0.0;
  double limit_value = 0.0;
  int step = 0;  // StepResult::index, one of viewer_steps()
  double time_s = 0.0;
  double s_m = 0.0;
  std::string where;      // body or attachment, when the check names one
  Eigen::Vector3d p_W{};  // the cable's centre line at s_m at that step
};

// The failed limit checks of the run, in the report's order.
[[nodiscard]] std::vector<ViewerMarker> viewer_markers(const ResultsFile& results);

// The motion steps the viewer holds, as indices into results.run.steps, increasing: those the
// frames show (every render.every-th and the last) and the step of every marker.
[[nodiscard]] std::vector<int> viewer_steps(const ResultsFile& results,
                                            const std::vector<ViewerMarker>& markers);

// The .glb the page embeds (docs/report-format.md, "viewer.html"). Deterministic: the same
// results give the same bytes. The results must fit their cable records (read_results() checks
// this); throws std::invalid_argument otherwise.
[[nodiscard]] std::string viewer_glb(const ResultsFile& results, const std::vector<int>& steps,
                                     const std::vector<ViewerMarker>& markers);

// The whole page: the template render/viewer/viewer.html with three.js, its licence, the title
// and the .glb filled in.
[[nodiscard]] std::string viewer_html(const ResultsFile& results);

struct ViewerSummary {
  int steps = 0;
  std::uintmax_t bytes = 0;  // of viewer.html
};

// Writes <dir>/viewer.html (nothing for a run without motion steps: steps = 0). Throws
// OutputError (sim/output_error.h) naming the file that cannot be written.
ViewerSummary write_viewer(const ResultsFile& results, const std::filesystem::path& dir);

}  // namespace wiresim::render
