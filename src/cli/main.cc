// The wiresim command line.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"wiresim: quasi-static simulation of cables and hoses on moving industrial robots"};
  app.set_version_flag("--version", std::string(WIRESIM_VERSION));
  app.require_subcommand(1);

  wiresim::VerifyOptions verify;
  CLI::App* verify_cmd = app.add_subcommand(
      "verify", "Run the verification suite (SPEC benchmarks with acceptance bounds)");
  verify_cmd->add_option("case", verify.case_name, "Case name or 'all' (see --list)")->default_val("all");
  verify_cmd->add_flag("--json", verify.json, "Print one JSON object per case instead of tables");
  verify_cmd->add_flag("--list", verify.list, "List the cases and exit");

  wiresim::RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Simulate a job: results, frames and report in DIR");
  run_cmd->add_option("job", run.job_path, "YAML job file")->required();
  run_cmd->add_option("-o,--output", run.output_dir,
                      "Output directory (default out/<job file stem>/); replaced only when the new "
                      "run has finished");
  run_cmd->add_flag("--no-render", run.no_render, "Do not render frames");
  run_cmd->add_flag("-q,--quiet", run.quiet, "No progress output, only the summary");
  run_cmd->add_option("--baseline", run.baseline_dir,
                      "A previous run's output directory: report.html lists what changed");
  constexpr const char* kAllowOutside =
      "Let the job read files (meshes, CSV) outside its own folder tree";
  run_cmd->add_flag("--allow-outside", run.allow_outside, kAllowOutside);

  wiresim::RenderOptions render;
  CLI::App* render_cmd =
      app.add_subcommand("render", "Re-render the frames of a finished run from DIR/results.json");
  render_cmd->add_option("dir", render.results_dir, "Output directory of `wiresim run`")->required();
  render_cmd->add_flag("--allow-outside", render.allow_outside, kAllowOutside);

  wiresim::CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "What moved between two runs of a job (exit 1 when something got worse)");
  compare_cmd->add_option("old", compare.old_dir, "Output directory of the reference run")->required();
  compare_cmd->add_option("new", compare.new_dir, "Output directory of the new run")->required();
  compare_cmd->add_option("--tolerance", compare.tolerance,
                          "Relative change below which a result counts as unchanged")
      ->default_val(1e-6);

  wiresim::ValidateOptions validate;
  CLI::App* validate_cmd = app.add_subcommand("validate", "Check a job file without running it");
  validate_cmd->add_option("job", validate.job_path, "YAML job file")->required();
  validate_cmd->add_flag("--allow-outside", validate.allow_outside, kAllowOutside);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (verify_cmd->parsed()) return wiresim::run_verify(verify);
    if (run_cmd->parsed()) return wiresim::run_run(run);
    if (validate_cmd->parsed()) return wiresim::run_validate(validate);
    if (render_cmd->parsed()) return wiresim::run_render(render);
    if (compare_cmd->parsed()) return wiresim::run_compare(compare);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wiresim: error: %s\n", e.what());
    return 3;
  }
  return 2;
}
