// `wiresim render DIR`: re-renders the frames of a finished run from DIR/results.json. Exit 0 ok,
// 2 unreadable results.
#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.h"
#include "job/load_job.h"
#include "render/frames.h"
#include "sim/results_json.h"

namespace wiresim {

int run_render(const RenderOptions& options) {
  const std::filesystem::path dir = options.results_dir;
  RunResult result;
  Job job;
  try {
    result = read_results(dir / "results.json");
    std::ifstream in(dir / "results.json");
    const nlohmann::json header = nlohmann::json::parse(in);
    job = load_job(header.at("job").at("path").get<std::string>(),
                   LoadOptions{options.allow_outside});
  } catch (const JobError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "wiresim: error: {}\n", e.what());
    return 2;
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
