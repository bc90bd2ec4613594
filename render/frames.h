// A run's results as pictures: one PNG per rendered step and view, and a contact sheet of the
// steps that matter (first, last, and each quantity's worst). Reads the results only
// (sim/results_json.h: as read from results.json, or as the run made them), never the job, its
// motion, its STL files or the solver.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "render/camera.h"
#include "render/scene.h"
#include "reports/key_frames.h"
#include "sim/results_json.h"

namespace wiresim::render {

struct FramesOptions {
  int threads = 2;  // PNG encoder threads (frames render on the calling thread meanwhile)
};

struct FramesSummary {
  int frames = 0;                     // PNG files written, contact sheet excluded
  double seconds = 0.0;               // wall time, PNG encoding included
  std::vector<std::string> files;     // relative to the output directory, in step order per view
  std::vector<std::string> warnings;  // optional outputs that could not be written (videos)
  // The first motion step and the worst step of every limit (merged where they share a step),
  // in step order, with their frame files per view; png left empty (the caller reads the files).
  std::vector<reports::KeyFrame> key_frames;
};

// Writes <dir>/frames/<view>_<step:05d>.png for every render.every-th motion step (the last one
// always) and every camera of results.render, and <dir>/contact_sheet.png. The bodies are those
// of results.run.world at each step's recorded poses (none in results of before version 2). The
// colour range of the field is fixed over the whole sequence, and so is the camera, so frames
// compare. With ffmpeg on PATH also <dir>/<view>.mp4, playing the motion in real time
// (render/video.h). Throws std::runtime_error when OpenGL (OSMesa), the font or a file is not
// available, and std::invalid_argument, before drawing anything, when the steps do not fit the
// cable records (node, section and contact counts) or the world (pose counts), which read_results()
// checks.
FramesSummary render_frames(const ResultsFile& results, const std::filesystem::path& dir,
                            const FramesOptions& options = {});

// One frame as render_frames draws it: the scene of results.run.steps[step] and the camera of
// `camera` (one of results.render's) for pictures of the given aspect (width / height). For
// tests and tools that look into one frame; checks the results as render_frames does.
struct FrameView {
  Scene scene;
  Camera camera;
};
[[nodiscard]] FrameView frame_view(const ResultsFile& results, int step, const CameraSpec& camera,
                                   double aspect);

// The steps the contact sheet shows, labelled, as indices into result.steps: the first and last
// motion step and the motion step where each quantity is worst (stress, bend radius, contact
// force, clamp force); a quantity no step has (no contact, a cable straight throughout) is left
// out. Empty without motion steps.
// The values are the simulation's per-step metrics (sim/step_metrics.h), as in the report.
[[nodiscard]] std::vector<std::pair<std::string, int>> contact_sheet_steps(
    const ResultsFile& results);

}  // namespace wiresim::render
