// The report's key frames: the first motion step and the worst step of every limit, each shown
// large and linked to its frame files (and to the 3-D viewer at that step when the run has one).
#pragma once

#include <string>
#include <vector>

namespace wiresim::reports {

// One key step as the frames drew it. files: relative to the output directory, one per view
// (the first is the one shown); png: the first file's bytes, embedded so that the report stays
// one self-contained file (empty: the image is linked, not embedded).
struct KeyFrame {
  std::string label;  // e.g. "first step", "worst min_bend_radius (FAIL), worst max_twist_rate"
  int step = -1;      // StepResult::index
  std::vector<std::string> files;
  std::string png;
};

// The key frames' section of report.html: per key frame a heading, the image full width
// linked to its file, links to every view's file and, with viewer, to viewer.html?step=N.
// Empty without key frames.
[[nodiscard]] std::string key_frames_html(const std::vector<KeyFrame>& frames, bool viewer);

}  // namespace wiresim::reports
