// `wiresim render DIR`: re-renders the frames of a finished run from DIR/results.json. DIR is
// replaced as a whole, atomically, like `wiresim run` replaces it. Exit 0 ok, 2 results unreadable
// or no longer matching their job (docs/results-format.md, "Validation"), or DIR not a wiresim
// output (or the working directory or a parent, a symbolic link), 4 the output cannot be written
// (path and reason named).
#include <exception>
#include <filesystem>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "job/load_job.h"
#include "render/frames.h"
#include "sim/output_dir.h"
#include "sim/results_json.h"
#include "sim/results_match.h"

namespace wiresim {

int run_render(const RenderOptions& options) {
  const std::filesystem::path dir = options.results_dir;
  RunResult result;
  Job job;
  try {
    // Everything is checked before anything is drawn: the file on its own, then against the job
    // it names (which may have been edited since the run).
    ResultsFile results = read_results(dir / "results.json");
    job = load_job(results.job_path, LoadOptions{options.allow_outside});
    check_results_match_job(results, job);
    result = std::move(results.run);
  } catch (const JobError& e) {
    fmt::print(stderr, "{}\nwiresim: the job of these results cannot be read\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {  // ResultsError: the file, the place in it and why
    fmt::print(stderr, "wiresim: error: {}\n", e.what());
    return kExitBadInput;
  }
  // Frames go to a staging copy of DIR (StagedDirectory: the same checks, cleanup and atomic
  // replacement as `wiresim run`); what was not re-rendered is carried over from the old DIR.
  StagingOptions staging_options;
  staging_options.replace_empty = false;
  staging_options.must_exist = true;
  staging_options.protected_dirs.push_back(
      {std::filesystem::absolute(job.path).parent_path(), "the folder of the job file"});
  StagedDirectory staged(dir, staging_options);
  const render::FramesSummary frames = render::render_frames(job, result, staged.path());
  staged.carry_over_previous();
  staged.commit();
  fmt::print("rendered {} frames in {:.2f} s ({:.1f} frames/s)\n", frames.frames, frames.seconds,
             frames.seconds > 0.0 ? frames.frames / frames.seconds : 0.0);
  return kExitOk;
}

}  // namespace wiresim
