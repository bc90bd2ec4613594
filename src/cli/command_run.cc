// `wiresim run JOB.yaml [-o DIR]`: load and check the job and the output directory, simulate
// every step, write the results atomically, print a summary. Exit 0 ok, 1 a limit violated, 2 bad
// input (nothing written; DIR not a wiresim output, the job's folder, the working directory or a
// parent, a file or a symbolic link), 3 solver failure (the converged steps are written, status
// "failed"; a run without any converged step keeps a previous output instead), 4 the output
// cannot be written (path and reason named; found before the solve where possible).
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/progress.h"
#include "cli/run_results.h"
#include "job/load_job.h"
#include "render/frames.h"
#include "render/vtk_export.h"
#include "reports/cable_clearance_summary.h"
#include "reports/critical_points.h"
#include "reports/documents.h"
#include "reports/sliding_summary.h"
#include "reports/twist_summary.h"
#include "sim/attachment_clearance.h"
#include "sim/job_json.h"
#include "sim/motion.h"
#include "sim/output_dir.h"
#include "sim/output_error.h"
#include "sim/record_world.h"
#include "sim/results_json.h"
#include "sim/run.h"

namespace wiresim {
namespace {

std::filesystem::path default_output(const std::string& job_path) {
  return std::filesystem::path("out") / std::filesystem::path(job_path).stem();
}

std::string step_label(const StepResult& step) {
  if (step.phase == Phase::kMotion) return fmt::format("motion t = {:.3f} s", step.time_s);
  return fmt::format("{} {:.0f}%", phase_name(step.phase), 100.0 * step.phase_progress);
}

void print_summary(const reports::Report& report, const std::filesystem::path& dir) {
  const RunSummary& s = report.result.summary;
  fmt::print("{}: {}\n", report.job.name, s.ok ? "finished" : "FAILED");
  fmt::print("  steps              {} ({} motion)\n", s.steps, s.motion_steps);
  // The cables are solved side by side, each on its own thread: each one's count is its cost,
  // and the job's count is their sum.
  const std::vector<CableSpec>& cables = report.job.cables;
  const std::string together =
      cables.size() > 1 ? fmt::format(" for the {} cables together", cables.size()) : "";
  fmt::print("  Newton iterations  {} ({:.2f} per motion step{})\n", s.newton_iterations,
             s.motion_steps > 0 ? double(s.motion_newton_iterations) / s.motion_steps : 0.0,
             together);
  if (cables.size() > 1 && s.motion_steps > 0) {
    std::vector<long> per_cable(cables.size(), 0);
    for (const StepResult& step : report.result.steps) {
      if (step.phase != Phase::kMotion) continue;
      for (size_t c = 0; c < step.cables.size() && c < per_cable.size(); ++c) {
        per_cable[c] += step.cables[c].iterations;
      }
    }
    std::string line;
    for (size_t c = 0; c < cables.size(); ++c) {
      line += fmt::format("{}{} {:.2f}", c == 0 ? "" : ", ", cables[c].name,
                          double(per_cable[c]) / s.motion_steps);
    }
    fmt::print("    per cable        {} per motion step\n", line);
  }
  fmt::print("  cutbacks           {}\n", s.cutbacks);
  if (s.unstable_steps > 0) {
    fmt::print("  unstable steps     {} (tangent not positive definite)\n", s.unstable_steps);
  }
  if (s.snap_throughs > 0) {
    fmt::print("  snap-throughs      {} ({} in the motion)\n", s.snap_throughs,
               s.motion_snap_throughs);
  }
  const std::string critical = reports::describe_critical_points(report.result, report.job);
  if (!critical.empty()) fmt::print("  critical points    {}\n", critical);
  if (s.augmentations > 0) {
    fmt::print("  contact updates    {} ({} in the motion; among the Newton iterations)\n",
               s.augmentations, s.motion_augmentations);
  }
  fmt::print("  solve wall time    {:.3f} s\n", s.solve_seconds);
  using reports::CableStepMetrics;
  for (size_t i = 0; i < report.metrics.size(); ++i) {
    const reports::CableMetrics& cable = report.metrics[i];
    // A run that stopped shows what converged, and says so.
    fmt::print("  cable '{}' over the {}:\n", cable.cable,
               s.ok ? "motion" : "converged part of the motion (the run stopped)");
    const CableStepMetrics* stress =
        reports::worst_step(cable, &CableStepMetrics::max_stress_Pa, false);
    const CableStepMetrics* radius =
        reports::worst_step(cable, &CableStepMetrics::min_bend_radius_m, true);
    const CableStepMetrics* contact =
        reports::worst_step(cable, &CableStepMetrics::max_contact_force_N_m, false);
    const CableStepMetrics* clamp =
        reports::worst_step(cable, &CableStepMetrics::max_clamp_force_N, false);
    if (stress == nullptr || radius == nullptr || contact == nullptr || clamp == nullptr) {
      fmt::print("    no converged motion step\n");
      continue;
    }
    fmt::print("    max stress          {:.4g} MPa (step {}, s = {:.3f} m)\n",
               stress->max_stress_Pa.value * 1e-6, stress->step, stress->max_stress_Pa.s_m);
    fmt::print("    min bend radius     {:.4g} m (step {}, s = {:.3f} m)\n",
               radius->min_bend_radius_m.value, radius->step, radius->min_bend_radius_m.s_m);
    if (contact->max_contact_force_N_m.value > 0.0) {
      fmt::print("    max contact force   {:.4g} N/m on '{}' (step {})\n",
                 contact->max_contact_force_N_m.value, contact->max_contact_force_N_m.where,
                 contact->step);
    } else {
      fmt::print("    max contact force   none\n");
    }
    fmt::print("    max clamp force     {:.4g} N at '{}' (step {})\n",
               clamp->max_clamp_force_N.value, clamp->max_clamp_force_N.where, clamp->step);
    const CableStepMetrics* clearance =
        reports::worst_step(cable, &CableStepMetrics::min_clearance_m, true);
    if (clearance != nullptr && std::isfinite(clearance->min_clearance_m.value)) {
      const CableStepMetrics* body =
          reports::worst_step(cable, &CableStepMetrics::max_body_force_N, false);
      fmt::print("    min clearance       {:.4g} mm to '{}' (step {}, s = {:.3f} m)\n",
                 1e3 * clearance->min_clearance_m.value, clearance->min_clearance_m.where,
                 clearance->step, clearance->min_clearance_m.s_m);
      if (body != nullptr && body->max_body_force_N.value > 0.0) {
        fmt::print("    max body force      {:.4g} N on '{}' (step {})\n",
                   body->max_body_force_N.value, body->max_body_force_N.where, body->step);
      }
    }
    fmt::print("{}", reports::twist_summary(report, i));
  }
  // Pairs of cables (and cables with themselves), with a warning line for each that overlaps.
  fmt::print("{}", reports::cable_clearance_summary(report));
  fmt::print("{}", reports::sliding_summary(report));  // guides, rings, retraction devices
  for (const EmbeddedAttachment& e : report.result.embedded_attachments) {
    fmt::print("  warning            {}\n", describe(e));
  }
  if (!s.ok) fmt::print(stderr, "wiresim: error: {}\n", s.failure);
  fmt::print("  results            {}\n", dir.string());
}

}  // namespace

int run_run(const RunOptions& options) {
  Job job;
  try {
    job = load_job(options.job_path, LoadOptions{options.allow_outside});
  } catch (const JobError& e) {
    fmt::print(stderr, "{}\nwiresim: the job was rejected; nothing was written\n", e.what());
    return kExitBadInput;
  }
  for (const JobDiagnostic& warning : job.warnings) {
    fmt::print(stderr, "{}\n", format_warning(warning));
  }
  const std::filesystem::path dir = options.output_dir.empty()
                                        ? default_output(options.job_path)
                                        : std::filesystem::path(options.output_dir);
  // Before the solve: a folder that must not be replaced (UnsafeOutput, exit 2) or cannot be
  // written (OutputError, exit 4) costs the user no solving time.
  StagingOptions staging;
  staging.protected_dirs.push_back(
      {std::filesystem::absolute(job.path).parent_path(), "the folder of the job file"});
  StagedDirectory staged(dir, staging);
  if (staged.restored_interrupted()) {
    fmt::print(stderr,
               "wiresim: note: {} is the previous output again (a run was killed while it "
               "replaced it)\n",
               dir.string());
  }

  RunResult result;
  {
    Progress progress(stderr, !options.quiet);
    try {
      result = run_job(job, [&](const StepResult& step, int planned) {
        progress.update(step.index + 1, planned, step_label(step));
      });
    } catch (const std::invalid_argument& e) {
      progress.finish();
      fmt::print(stderr, "{}: {}\nwiresim: the job was rejected; nothing was written\n",
                 options.job_path, e.what());
      return kExitBadInput;
    }
    progress.finish();
  }
  // Nothing converged: an output with no step would only replace a previous one that shows
  // something. Without a previous one it is written, so that the user sees why.
  if (!result.summary.ok && result.steps.empty() && staged.has_previous()) {
    fmt::print("{}: FAILED before its first converged step\n", job.name);
    fmt::print(stderr, "wiresim: error: {}\nwiresim: the previous output in {} is kept unchanged\n",
               result.summary.failure, dir.string());
    return kExitSolverFailure;
  }

  // The world the pictures draw goes with the results (meshes copied into DIR/meshes/), so that
  // they render without the job. The job's meshes were read before the solve: a failure here is
  // a file that changed since.
  try {
    record_world(job, result);
  } catch (const std::exception& e) {
    fmt::print(stderr, "wiresim: error: {}\n", e.what());
    return kExitBadInput;
  }
  staged.write_file("results.json", [&](const StagedDirectory::ByteSink& sink) {
    write_results_json(job, result, sink);
  });
  for (const WorldMesh& mesh : result.world.meshes) {
    staged.write_file(mesh.file, world_mesh_stl(mesh));
  }
  staged.write_file("job.json", job_json(job));
  staged.write_file("steps.csv", steps_csv(job, result));
  std::string render_line;
  std::vector<reports::KeyFrame> key_frame_list;
  // What the frames and exports draw: the results as `wiresim render` reads them back.
  const bool draws = !options.no_render && (job.render.enabled || job.render.vtk);
  const ResultsFile drawn = draws ? results_file(job, result) : ResultsFile{};
  if (!options.no_render && job.render.enabled) {
    // The results stand on their own: a rendering problem (no OpenGL, no font) is reported but
    // does not cost the user the solve.
    try {
      const render::FramesSummary frames = render::render_frames(drawn, staged.path());
      key_frame_list = frames.key_frames;
      render_line =
          fmt::format("  frames             {} in {:.2f} s ({:.1f} frames/s)\n", frames.frames,
                      frames.seconds, frames.seconds > 0.0 ? frames.frames / frames.seconds : 0.0);
      for (const std::string& file : frames.files) {
        if (file.ends_with(".mp4")) render_line += fmt::format("  video              {}\n", file);
      }
      for (const std::string& warning : frames.warnings) {
        render_line += fmt::format("  warning            {}\n", warning);
      }
    } catch (const OutputError&) {
      throw;  // the disk, not the picture: exit 4 like every other write
    } catch (const std::exception& e) {
      render_line = fmt::format("  frames             none: {}\n", e.what());
    }
  }
  const bool viewer = !options.no_render && job.render.enabled && job.render.viewer;
  if (viewer) render_line += write_viewer_line(drawn, staged.path());
  if (!options.no_render && job.render.vtk) {  // ParaView files, render/vtk_export.h
    const render::VtkSummary vtk = render::write_vtk(drawn, staged.path());
    render_line += fmt::format("  vtk                {} steps in vtk/wiresim.pvd\n", vtk.steps);
  }
  const reports::Report report = reports::make_report(job, result);
  std::string key_frames;
  if (std::ifstream sheet(staged.path() / "contact_sheet.png", std::ios::binary); sheet) {
    key_frames.assign(std::istreambuf_iterator<char>(sheet), {});
  }
  // Names are checked UTF-8 by the loader; replace, never throw, should one slip through.
  staged.write_file("report.json", reports::report_json(report).dump(
                                       1, ' ', false, nlohmann::json::error_handler_t::replace) +
                                       "\n");
  staged.write_file("report.md", reports::report_markdown(report));
  staged.write_file("junit.xml", reports::junit_xml(report));
  std::optional<reports::Baseline> baseline;
  if (!options.baseline_dir.empty()) {
    baseline = reports::make_baseline(options.baseline_dir, staged.path());
    if (!baseline->error.empty()) {
      fmt::print(stderr, "wiresim: warning: no comparison with the baseline: {}\n",
                 baseline->error);
    }
  }
  // The key frames large in the report, embedded from the files just written.
  for (reports::KeyFrame& k : key_frame_list) {
    if (std::ifstream png(staged.path() / k.files.front(), std::ios::binary); png) {
      k.png.assign(std::istreambuf_iterator<char>(png), {});
    }
  }
  staged.write_file(
      "report.html",
      reports::report_html(report, key_frames, baseline ? &*baseline : nullptr, key_frame_list,
                           viewer && std::filesystem::exists(staged.path() / "viewer.html")));
  staged.commit();
  print_summary(report, dir);
  fmt::print("{}", render_line);
  for (const reports::LimitCheck& check : report.checks) {
    fmt::print("  {}\n", reports::describe(check));
  }
  const reports::CheckCounts counts = reports::count_checks(report.checks);
  fmt::print("  limits             {}\n", reports::describe(counts));
  // A run that stopped is a solver failure whatever its checks say (they are not all judged).
  if (!result.summary.ok) return kExitSolverFailure;
  if (counts.failed > 0 || counts.not_evaluated > 0) {
    fmt::print(stderr, "wiresim: {} (see {})\n",
               counts.failed > 0 ? "a limit is violated" : "a limit could not be evaluated",
               (dir / "report.md").string());
    return kExitLimitViolated;
  }
  return kExitOk;
}

}  // namespace wiresim
