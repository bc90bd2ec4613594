// `wiresim render DIR`: re-renders the frames of a finished run from DIR/results.json. Exit 0 ok,
// 2 results unreadable or no longer matching their job (docs/results-format.md, "Validation").
#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <string>
#include <utility>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "job/load_job.h"
#include "render/frames.h"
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
    job = load_job(results.job_path);
    check_results_match_job(results, job);
    result = std::move(results.run);
  } catch (const JobError& e) {
    fmt::print(stderr, "{}\nwiresim: the job of these results cannot be read\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {  // ResultsError: the file, the place in it and why
    fmt::print(stderr, "wiresim: error: {}\n", e.what());
    return kExitBadInput;
  }
  // Frames go to a staging folder first; the old frames are replaced only when all are done.
  const std::filesystem::path staging = dir / ".render.tmp";
  std::filesystem::remove_all(staging);
  const render::FramesSummary frames = render::render_frames(job, result, staging);
  // Everything rendered (frames/, the contact sheet, videos) replaces its old version.
  for (const std::filesystem::directory_entry& entry :
       std::filesystem::directory_iterator(staging)) {
    const std::filesystem::path target = dir / entry.path().filename();
    std::filesystem::remove_all(target);
    std::filesystem::rename(entry.path(), target);
  }
  std::filesystem::remove_all(staging);
  fmt::print("rendered {} frames in {:.2f} s ({:.1f} frames/s)\n", frames.frames, frames.seconds,
             frames.seconds > 0.0 ? frames.frames / frames.seconds : 0.0);
  return 0;
}

}  // namespace wiresim
