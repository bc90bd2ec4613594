// Progress of a long run: a redrawn bar with ETA on a terminal, plain log lines otherwise.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace wiresim {

class Progress {
 public:
  // Draws to `out` (stderr by default); the bar is used only when out is a terminal.
  explicit Progress(std::FILE* out = stderr, bool enabled = true);
  // done of total steps finished; label says what (e.g. "motion t = 12.3 s").
  void update(int done, int total, const std::string& label);
  // Ends the bar's line.
  void finish();

 private:
  std::FILE* out_;
  bool enabled_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  int last_logged_percent_ = -1;
};

}  // namespace wiresim
