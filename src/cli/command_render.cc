// `wiresim render DIR`: re-renders the frames and viewer.html of a finished run from
// DIR/results.json and the meshes stored next to it; the job, its motion and its STL files are not
// read (results of before wiresim.results/2 hold no body poses: for those the job is read and must
// still match). DIR is replaced as a whole, atomically, like `wiresim run` replaces it. Exit 0 ok,
// 2 results unreadable (docs/results-format.md, "Validation"), an old file's job unreadable or no
// longer matching, or DIR not a wiresim output (or the working directory or a parent, a symbolic
// link), 4 the output cannot be written (path and reason named).
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/run_results.h"
#include "render/frames.h"
#include "sim/output_dir.h"
#include "sim/results_json.h"

namespace wiresim {

int run_render(const RenderOptions& options) {
  const std::filesystem::path dir = options.results_dir;
  ResultsFile results;
  if (const int code = read_run_results(dir, options.allow_outside, results); code != kExitOk) {
    return code;
  }
  // Frames go to a staging copy of DIR; what was not re-rendered is carried over from the old DIR.
  StagedDirectory staged(dir, rewrite_staging(results));
  const render::FramesSummary frames = render::render_frames(results, staged.path());
  const std::string viewer = results.render.viewer ? write_viewer_line(results, staged.path()) : "";
  staged.carry_over_previous();
  staged.commit();
  fmt::print("rendered {} frames in {:.2f} s ({:.1f} frames/s)\n", frames.frames, frames.seconds,
             frames.seconds > 0.0 ? frames.frames / frames.seconds : 0.0);
  fmt::print("{}", viewer);
  return kExitOk;
}

}  // namespace wiresim
