// The wiresim command line.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/help.h"
#include "sim/output_error.h"

int main(int argc, char** argv) {
  CLI::App app{"wiresim: quasi-static simulation of cables and hoses on moving industrial robots"};
  app.set_version_flag("--version", std::string(WIRESIM_VERSION));
  app.require_subcommand(0, 1);  // none: print the help

  wiresim::VerifyOptions verify;
  CLI::App* verify_cmd = app.add_subcommand(
      "verify", "Run the verification suite (the thesis' benchmarks with acceptance bounds)");
  verify_cmd->add_option("case", verify.case_name, "Case name or 'all' (see --list)")
      ->default_val("all");
  verify_cmd->add_flag("--json", verify.json, "Print one JSON object per case instead of tables");
  verify_cmd->add_flag("--list", verify.list, "List the cases and exit");
  verify_cmd->footer(wiresim::verify_help_footer());

  wiresim::RunOptions run;
  CLI::App* run_cmd =
      app.add_subcommand("run", "Simulate a job: results, frames and report in DIR");
  run_cmd->add_option("job", run.job_path, "YAML job file")->required();
  run_cmd->add_option("-o,--output", run.output_dir,
                      "Output directory (default out/<job file stem>/); replaced as a whole, only "
                      "when wiresim wrote it, once the new run has finished");
  run_cmd->add_flag("--no-render", run.no_render, "Do not render frames");
  run_cmd->add_flag("-q,--quiet", run.quiet, "No progress output, only the summary");
  run_cmd->add_option("--baseline", run.baseline_dir,
                      "A previous run's output directory: report.html lists what changed");
  constexpr const char* kAllowOutside =
      "Let the job read files (meshes, CSV) outside its own folder tree";
  run_cmd->add_flag("--allow-outside", run.allow_outside, kAllowOutside);
  run_cmd->footer(wiresim::run_help_footer());

  wiresim::RenderOptions render;
  CLI::App* render_cmd =
      app.add_subcommand("render", "Re-render the frames of a finished run from DIR/results.json");
  render_cmd->add_option("dir", render.results_dir, "Output directory of `wiresim run`")
      ->required();
  render_cmd->add_flag("--allow-outside", render.allow_outside, kAllowOutside);
  render_cmd->footer(wiresim::render_help_footer());

  wiresim::ExportOptions export_options;
  CLI::App* export_cmd =
      app.add_subcommand("export", "Write a finished run's results for other tools (--vtk)");
  export_cmd->add_option("dir", export_options.results_dir, "Output directory of `wiresim run`")
      ->required();
  export_cmd->add_flag("--vtk", export_options.vtk,
                       "ParaView files: DIR/vtk/wiresim.pvd and a .vtp per step");
  export_cmd->add_flag("--allow-outside", export_options.allow_outside, kAllowOutside);
  export_cmd->footer(wiresim::export_help_footer());

  wiresim::CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "What moved between two runs of a job (exit 1 when something got worse)");
  compare_cmd->add_option("old", compare.old_dir, "Output directory of the reference run")
      ->required();
  compare_cmd->add_option("new", compare.new_dir, "Output directory of the new run")->required();
  compare_cmd
      ->add_option("--tolerance", compare.tolerance,
                   "Relative change up to which a result counts as unchanged (finite, >= 0)")
      ->default_val(1e-6)
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            // strtod reads "nan" and "inf" too; a tolerance must be a real, non-negative number.
            char* end = nullptr;
            const double x = std::strtod(text.c_str(), &end);
            if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x) || x < 0.0) {
              return "the tolerance must be a finite number >= 0 (a relative change such as "
                     "1e-6), got '" +
                     text + "'";
            }
            return "";
          },
          "FINITE >= 0"));
  compare_cmd->add_flag("--allow-missing", compare.allow_missing,
                        "Compare the cables both runs have and list the others (without it, a "
                        "cable in one run only is an error, exit 2)");
  compare_cmd->footer(wiresim::compare_help_footer());

  wiresim::ValidateOptions validate;
  CLI::App* validate_cmd = app.add_subcommand("validate", "Check a job file without running it");
  validate_cmd->add_option("job", validate.job_path, "YAML job file")->required();
  validate_cmd->add_flag("--allow-outside", validate.allow_outside, kAllowOutside);
  validate_cmd->footer(wiresim::validate_help_footer());

  wiresim::SweepOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "Run a job over a grid of values (--vary PATH=VALUES): table, heat map, junit");
  // Not required by CLI11: `wiresim sweep merge …` has neither (run_sweep names what is missing).
  sweep_cmd->add_option("job", sweep.job_path, "YAML job file");
  sweep_cmd
      ->add_option("--vary", sweep.vary,
                   "PATH=VALUES: a key path as wiresim's messages write it "
                   "(cables[0].length, cables[0].attachments[name=forearm_clamp].s) and a list "
                   "(3800,4000,4200) or a range start:stop:count (3600:4400:9); repeat for a grid")
      ->expected(1)
      ->take_all();
  sweep_cmd->add_flag("--zip", sweep.zip,
                      "Take the i-th value of every --vary together instead of the grid");
  sweep_cmd->add_option("-o,--output", sweep.output_dir,
                        "Output directory (default out/<job file stem>_sweep/); replaced as a "
                        "whole, only when wiresim wrote it, once every variant has run");
  sweep_cmd->add_option("-j,--jobs", sweep.jobs, "Variants run at a time (default: one per core)");
  sweep_cmd->add_flag("--no-render", sweep.no_render, "Do not render the variants' frames");
  sweep_cmd->add_flag("-q,--quiet", sweep.quiet, "No progress output, only the summary");
  sweep_cmd->add_flag("--allow-outside", sweep.allow_outside, kAllowOutside);
  sweep_cmd->add_option("--emit", sweep.emit,
                        "github|gitlab|slurm: write the validated variants, run-variant.sh and a "
                        "GitHub Actions matrix, a GitLab parallel:matrix include or a Slurm job "
                        "array into DIR; nothing is run here (then `wiresim sweep merge`)");
  sweep_cmd->footer(wiresim::sweep_help_footer());

  wiresim::SweepMergeOptions merge;
  CLI::App* merge_cmd = sweep_cmd->add_subcommand(
      "merge", "Build a sweep's index from runs made elsewhere (after sweep --emit)");
  merge_cmd->add_option("dir", merge.dir, "The folder `wiresim sweep --emit` wrote")->required();
  merge_cmd->add_option("run_dirs", merge.run_dirs,
                        "The variants' run directories, gathered from the machines (any names)");
  merge_cmd->add_option("-o,--output", merge.output_dir,
                        "Output directory (default DIR itself); replaced as a whole, only when "
                        "wiresim wrote it");
  merge_cmd->footer(wiresim::sweep_merge_help_footer());

  wiresim::OptimizeOptions optimize;
  CLI::App* optimize_cmd = app.add_subcommand(
      "optimize", "Search values of a job (--vary PATH=MIN:MAX) for the best passing variant");
  optimize_cmd->add_option("job", optimize.job_path, "YAML job file")->required();
  optimize_cmd
      ->add_option("--vary", optimize.vary,
                   "PATH=MIN:MAX: a number of the job (key path as for sweep) and its range; "
                   "1 to 4 of them")
      ->expected(1)
      ->take_all();
  optimize_cmd->add_option(
      "--objective", optimize.objective,
      "worst_margin (the largest worst margin) or length (the smallest value of the first --vary "
      "that passes)");
  optimize_cmd
      ->add_option("--subject-to", optimize.subject_to,
                   "all_limits: a best variant passes every limit")
      ->default_val("all_limits");
  optimize_cmd->add_option("--tolerance", optimize.tolerance,
                           "How close the search gets, in the job's units of the first --vary "
                           "(default 1 mm for a length, else (MAX-MIN)/1000)");
  optimize_cmd->add_option("--max-runs", optimize.max_runs,
                           "The most runs (default 40; a bisection needs about log2(range/tol)+2)");
  optimize_cmd->add_option("-o,--output", optimize.output_dir,
                           "Output directory (default out/<job file stem>_optimize/)");
  optimize_cmd->add_option("-j,--jobs", optimize.jobs,
                           "Runs at a time where a search has several to make (default: cores)");
  optimize_cmd->add_flag("--no-render", optimize.no_render, "Do not render the runs' frames");
  optimize_cmd->add_flag("-q,--quiet", optimize.quiet, "No progress output, only the summary");
  optimize_cmd->add_flag("--allow-outside", optimize.allow_outside, kAllowOutside);
  optimize_cmd->footer(wiresim::optimize_help_footer());
  app.footer(wiresim::main_help_footer());

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? wiresim::kExitOk : wiresim::kExitBadInput;
  }
  if (app.get_subcommands().empty()) {
    std::fputs(app.help().c_str(), stdout);
    return wiresim::kExitOk;
  }
  try {
    if (verify_cmd->parsed()) return wiresim::run_verify(verify);
    if (run_cmd->parsed()) return wiresim::run_run(run);
    if (validate_cmd->parsed()) return wiresim::run_validate(validate);
    if (render_cmd->parsed()) return wiresim::run_render(render);
    if (export_cmd->parsed()) return wiresim::run_export(export_options);
    if (compare_cmd->parsed()) return wiresim::run_compare(compare);
    if (merge_cmd->parsed()) return wiresim::run_sweep_merge(merge);
    if (sweep_cmd->parsed()) return wiresim::run_sweep(sweep);
    if (optimize_cmd->parsed()) return wiresim::run_optimize(optimize);
  } catch (const wiresim::UnsafeOutput& e) {
    std::fprintf(stderr, "wiresim: error: %s\n", e.what());
    return wiresim::kExitBadInput;
  } catch (const wiresim::OutputError& e) {
    std::fprintf(stderr, "wiresim: error: %s\n", e.what());
    return wiresim::kExitOutputError;
  } catch (const std::filesystem::filesystem_error& e) {
    // Its what() names the path(s) and the reason.
    std::fprintf(stderr, "wiresim: error: %s\n", e.what());
    return wiresim::kExitOutputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wiresim: error: %s\n", e.what());
    return wiresim::kExitSolverFailure;
  }
  return wiresim::kExitBadInput;
}
