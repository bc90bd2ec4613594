// Two runs of the same job side by side: which numbers moved by more than a tolerance (the
// nightly regression view of `wiresim compare`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace wiresim::reports {

struct Change {
  std::string cable;
  std::string quantity;  // e.g. "length", "max_stress"
  double old_value = 0.0;
  double new_value = 0.0;
  double relative = 0.0;  // (new - old) / |old|, or new - old when old is 0
  bool worse = false;     // a result moved in the unsafe direction (inputs are never "worse")
};

// Reads DIR/results.json and DIR/report.json of both runs. Lists every input (cable length,
// radius, element count) that differs and every result whose relative change exceeds
// tolerance. Throws std::runtime_error naming a file that is missing or unreadable.
[[nodiscard]] std::vector<Change> compare_runs(const std::filesystem::path& old_dir,
                                               const std::filesystem::path& new_dir,
                                               double tolerance);

[[nodiscard]] std::string describe(const Change& change);

}  // namespace wiresim::reports
