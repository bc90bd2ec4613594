// The results of a finished run, for the commands that draw or export them (`render`, `export`).
#pragma once

#include <filesystem>
#include <string>

#include "sim/output_dir.h"
#include "sim/results_json.h"

namespace wiresim {

// Reads dir/results.json and its meshes, checked completely. Results of before
// wiresim.results/2 hold no world: their job is read (allow_outside as `run` takes it), checked
// to still match and its world recorded. Returns kExitOk with results filled, or kExitBadInput
// after printing to standard error why (the file and place, or that an old file's job cannot
// be read).
[[nodiscard]] int read_run_results(const std::filesystem::path& dir, bool allow_outside,
                                   ResultsFile& results);

// How `render` and `export` stage their rewrite of a run's DIR (StagedDirectory: the same checks,
// cleanup and atomic replacement as `wiresim run`): DIR must exist, and the folder of the run's
// job file is never replaced. Afterwards carry_over_previous() keeps what was not rewritten.
[[nodiscard]] StagingOptions rewrite_staging(const ResultsFile& results);

// Writes dir/viewer.html (render/viewer.h) and returns the summary's line for it:
// "  viewer             viewer.html, N steps, X MB in T s\n" (nothing for a run without motion).
[[nodiscard]] std::string write_viewer_line(const ResultsFile& results,
                                            const std::filesystem::path& dir);

}  // namespace wiresim
