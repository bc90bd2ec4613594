// `wiresim run JOB.yaml [-o DIR]`: load and check the job, simulate every step, write the results
// atomically, print a summary. Exit 0 ok, 2 bad input (nothing written), 3 solver failure (the
// converged steps are written, status "failed").
#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.h"
#include "cli/progress.h"
#include "job/load_job.h"
#include "render/frames.h"
#include "reports/documents.h"
#include "sim/attachment_clearance.h"
#include "sim/motion.h"
#include "sim/output_dir.h"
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

// The step whose quantity q is worst: the largest, or the smallest with `smallest`.
const reports::CableStepMetrics* worst_step(const reports::CableMetrics& cable,
                                            reports::WorstPoint reports::CableStepMetrics::*q,
                                            bool smallest = false) {
  const reports::CableStepMetrics* worst = nullptr;
  for (const reports::CableStepMetrics& step : cable.steps) {
    const double value = (step.*q).value;
    if (worst == nullptr || (smallest ? value < ((*worst).*q).value : value > ((*worst).*q).value)) {
      worst = &step;
    }
  }
  return worst;
}

void print_summary(const reports::Report& report, const std::filesystem::path& dir) {
  const RunSummary& s = report.result.summary;
  fmt::print("{}: {}\n", report.job.name, s.ok ? "finished" : "FAILED");
  fmt::print("  steps              {} ({} motion)\n", s.steps, s.motion_steps);
  fmt::print("  Newton iterations  {} ({:.2f} per motion step)\n", s.newton_iterations,
             s.motion_steps > 0 ? double(s.motion_newton_iterations) / s.motion_steps : 0.0);
  fmt::print("  cutbacks           {}\n", s.cutbacks);
  if (s.unstable_steps > 0) {
    fmt::print("  unstable steps     {} (tangent not positive definite)\n", s.unstable_steps);
  }
  if (s.snap_throughs > 0) {
    fmt::print("  snap-throughs      {} ({} in the motion)\n", s.snap_throughs,
               s.motion_snap_throughs);
  }
  fmt::print("  solve wall time    {:.3f} s\n", s.solve_seconds);
  using reports::CableStepMetrics;
  for (const reports::CableMetrics& cable : report.metrics) {
    fmt::print("  cable '{}' over the motion:\n", cable.cable);
    const CableStepMetrics* stress = worst_step(cable, &CableStepMetrics::max_stress_Pa);
    if (stress == nullptr) {
      fmt::print("    no converged motion step\n");
      continue;
    }
    const CableStepMetrics* radius = worst_step(cable, &CableStepMetrics::min_bend_radius_m, true);
    const CableStepMetrics* contact = worst_step(cable, &CableStepMetrics::max_contact_force_N_m);
    const CableStepMetrics* clamp = worst_step(cable, &CableStepMetrics::max_clamp_force_N);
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
  }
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
    return 2;
  }
  for (const JobDiagnostic& warning : job.warnings) {
    fmt::print(stderr, "{}\n", format_warning(warning));
  }
  const std::filesystem::path dir =
      options.output_dir.empty() ? default_output(options.job_path)
                                 : std::filesystem::path(options.output_dir);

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
      return 2;
    }
    progress.finish();
  }

  StagedDirectory staged(dir);
  staged.write_file("results.json", results_json(job, result));
  staged.write_file("steps.csv", steps_csv(job, result));
  std::string render_line;
  if (!options.no_render && job.render.enabled) {
    // The results stand on their own: a rendering problem (no OpenGL, no font) is reported but
    // does not cost the user the solve.
    try {
      const render::FramesSummary frames = render::render_frames(job, result, staged.path());
      render_line = fmt::format("  frames             {} in {:.2f} s ({:.1f} frames/s)\n",
                                frames.frames, frames.seconds,
                                frames.seconds > 0.0 ? frames.frames / frames.seconds : 0.0);
      for (const std::string& file : frames.files) {
        if (file.ends_with(".mp4")) render_line += fmt::format("  video              {}\n", file);
      }
      for (const std::string& warning : frames.warnings) {
        render_line += fmt::format("  warning            {}\n", warning);
      }
    } catch (const std::exception& e) {
      render_line = fmt::format("  frames             none: {}\n", e.what());
    }
  }
  const reports::Report report = reports::make_report(job, result);
  std::string key_frames;
  if (std::ifstream sheet(staged.path() / "contact_sheet.png", std::ios::binary); sheet) {
    key_frames.assign(std::istreambuf_iterator<char>(sheet), {});
  }
  staged.write_file("report.json", reports::report_json(report).dump(1) + "\n");
  staged.write_file("report.md", reports::report_markdown(report));
  staged.write_file("junit.xml", reports::junit_xml(report));
  std::vector<reports::Change> changes;
  const bool compare = !options.baseline_dir.empty();
  if (compare) {
    try {
      changes = reports::compare_runs(options.baseline_dir, staged.path(), 1e-6);
    } catch (const std::exception& e) {
      fmt::print(stderr, "wiresim: warning: no comparison with the baseline: {}\n", e.what());
    }
  }
  staged.write_file("report.html", reports::report_html(report, key_frames,
                                                        compare ? &changes : nullptr,
                                                        options.baseline_dir));
  staged.commit();
  print_summary(report, dir);
  fmt::print("{}", render_line);
  for (const reports::LimitCheck& check : report.checks) {
    fmt::print("  {}\n", reports::describe(check));
  }
  if (result.summary.ok && !reports::all_passed(report.checks)) {
    fmt::print(stderr, "wiresim: a limit is violated (see {})\n", (dir / "report.md").string());
    return 1;
  }
  return result.summary.ok ? 0 : 3;
}

}  // namespace wiresim
