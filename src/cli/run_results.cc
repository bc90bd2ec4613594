#include "cli/run_results.h"

#include <chrono>
#include <exception>
#include <utility>

#include <fmt/format.h>

#include "cli/exit_codes.h"
#include "job/load_job.h"
#include "render/viewer.h"
#include "sim/record_world.h"
#include "sim/results_match.h"

namespace wiresim {

StagingOptions rewrite_staging(const ResultsFile& results) {
  StagingOptions options;
  options.replace_empty = false;
  options.must_exist = true;
  options.protected_dirs.push_back(
      {std::filesystem::absolute(results.job_path).parent_path(), "the folder of the job file"});
  return options;
}

int read_run_results(const std::filesystem::path& dir, bool allow_outside, ResultsFile& results) {
  try {
    // Everything is checked before anything is drawn: the file and its meshes on their own; an
    // old file also against the job it names (which may have been edited since the run).
    results = read_results(dir / "results.json");
    if (results.version >= 2) return kExitOk;
    Job job;
    try {
      job = load_job(results.job_path, LoadOptions{allow_outside});
    } catch (const JobError& e) {
      fmt::print(stderr,
                 "{}\nwiresim: {} is {}, which holds no body poses: rendering it needs its job {}, "
                 "which cannot be read (run the job again to write results that render on their "
                 "own)\n",
                 e.what(), (dir / "results.json").string(), kResultsSchemaV1,
                 results.job_path.string());
      return kExitBadInput;
    }
    check_results_match_job(results, job);
    RunResult run = std::move(results.run);
    record_world(job, run);
    results = results_file(job, std::move(run));
  } catch (const std::exception& e) {  // ResultsError: the file, the place in it and why
    fmt::print(stderr, "wiresim: error: {}\n", e.what());
    return kExitBadInput;
  }
  return kExitOk;
}

std::string write_viewer_line(const ResultsFile& results, const std::filesystem::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  const render::ViewerSummary viewer = render::write_viewer(results, dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (viewer.steps == 0) return {};
  return fmt::format("  viewer             viewer.html, {} steps, {:.1f} MB in {:.2f} s\n",
                     viewer.steps, static_cast<double>(viewer.bytes) / 1e6, seconds);
}

}  // namespace wiresim
