// `wiresim sweep JOB.yaml --vary PATH=VALUES … [-o DIR] [-j N]`: one job varied over a grid of
// values (or pairwise with --zip). Every variant is a complete job file in DIR/variants/, run as
// its own `wiresim run` process (N at a time) into DIR/runs/<id>/; the table of all variants is
// DIR/index.html, sweep.json, sweep.csv and junit.xml. DIR is written atomically like a run's.
// Exit 0 every variant passed, 1 a variant violated a limit, was invalid or failed, 2 bad input
// (the job, a --vary; nothing run), 4 the output cannot be written. docs/sweeps.md.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "contact/untrusted_file.h"
#include "job/load_job.h"
#include "reports/sweep_documents.h"
#include "sim/job_json.h"
#include "sim/output_dir.h"
#include "sim/output_error.h"
#include "sweep/fanout.h"
#include "sweep/merge.h"
#include "sweep/process_pool.h"
#include "sweep/sweep_input.h"
#include "sweep/sweep_result.h"
#include "sweep/variant_job.h"
#include "sweep/vary.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;
using sweep::Verdict;

fs::path default_output(const std::string& job_path) {
  return fs::path("out") / (fs::path(job_path).stem().string() + "_sweep");
}

// "pass", "FAIL" … for the terminal.
const char* verdict_word(Verdict v) {
  switch (v) {
    case Verdict::kPassed:
      return "pass";
    case Verdict::kLimitViolated:
      return "FAIL";
    case Verdict::kInvalid:
      return "INVALID";
    case Verdict::kSolverFailure:
      return "SOLVER FAILURE";
    case Verdict::kOutputError:
      return "OUTPUT ERROR";
    case Verdict::kCrashed:
      break;
  }
  return "CRASHED";
}

std::string values_text(const std::vector<sweep::Vary>& varies, const sweep::VariantResult& v) {
  std::string out;
  for (std::size_t i = 0; i < varies.size(); ++i) {
    out += fmt::format("{}{}={}", out.empty() ? "" : " ", varies[i].path, v.values[i]);
  }
  return out;
}

std::string result_text(const sweep::VariantResult& v) {
  std::string out = verdict_word(v.verdict);
  if (v.worst_margin) {
    out += fmt::format(", worst margin {:.1f} % ({})", 100.0 * *v.worst_margin, v.worst_check);
  } else if (v.verdict != Verdict::kPassed && !v.message.empty()) {
    const std::string first = v.message.substr(0, v.message.find('\n'));
    out += ": " + first;
  }
  return out;
}

// The bad-input report: every problem, then what happened.
int bad_input(const std::vector<std::string>& problems) {
  for (const std::string& p : problems) fmt::print(stderr, "{}\n", p);
  fmt::print(stderr, "wiresim: the sweep was rejected; nothing was run or written\n");
  return kExitBadInput;
}

// The document files of a sweep and its summary on standard output: the same for a local
// sweep and a merged one. Returns the exit code.
int write_and_report(StagedDirectory& staged, const sweep::SweepResult& result, const fs::path& dir,
                     const char* what, bool merged) {
  staged.write_file("sweep.json", reports::sweep_json(result).dump(
                                      1, ' ', false, nlohmann::json::error_handler_t::replace) +
                                      "\n");
  staged.write_file("sweep.csv", reports::sweep_csv(result));
  staged.write_file("junit.xml", reports::sweep_junit_xml(result));
  staged.write_file("index.html", reports::sweep_index_html(result));
  staged.commit();

  fmt::print("{}: {} of {} ({})\n", result.job_name, what, result.job_file,
             result.zip ? "values pairwise" : "grid");
  for (const sweep::VariantResult& v : result.variants) {
    fmt::print("  {}  {}  {}\n", v.id, values_text(result.varies, v), result_text(v));
  }
  const sweep::VerdictCounts counts = sweep::count_verdicts(result);
  fmt::print("  variants           {}\n", sweep::describe(counts));
  if (merged) {
    fmt::print("  run time           {:.1f} s in all, {} run(s) merged\n", result.seconds,
               result.parallel);
  } else {
    fmt::print("  wall time          {:.1f} s ({} at a time)\n", result.seconds, result.parallel);
  }
  fmt::print("  results            {} (open index.html)\n", dir.string());
  if (counts.passed != static_cast<int>(result.variants.size())) {
    fmt::print(stderr, "wiresim: not every variant passed (see {})\n",
               (dir / "index.html").string());
    return kExitLimitViolated;
  }
  return kExitOk;
}

StagingOptions sweep_staging(const fs::path& job_path) {
  StagingOptions staging;
  staging.protected_dirs.push_back(
      {fs::absolute(job_path).parent_path(), "the folder of the job file"});
  return staging;
}

int emit_sweep(const SweepOptions& options, const sweep::SweepInput& input,
               const std::vector<sweep::Variant>& variants, const fs::path& dir);

}  // namespace

int run_sweep(const SweepOptions& options) {
  std::vector<std::string> problems;
  if (options.job_path.empty()) {
    problems.push_back("wiresim sweep: give the job file, e.g. wiresim sweep JOB.yaml --vary ...");
    return bad_input(problems);
  }
  if (options.vary.empty()) {
    problems.push_back(
        "wiresim sweep: give at least one --vary PATH=VALUES, e.g. --vary "
        "cables[0].length=3800:4200:5");
  }
  if (options.jobs < 0) {
    problems.push_back(
        fmt::format("-j {}: the number of variants run at a time must be >= 1 "
                    "(0 or none: one per core)",
                    options.jobs));
  }
  if (!options.emit.empty() && options.emit != "github" && options.emit != "gitlab" &&
      options.emit != "slurm") {
    problems.push_back(
        fmt::format("--emit {}: unknown; give github (a GitHub Actions matrix), "
                    "gitlab (a GitLab parallel:matrix) or slurm (a job array)",
                    options.emit));
  }
  std::vector<sweep::VaryArgument> arguments;
  for (const std::string& text : options.vary) {
    try {
      arguments.push_back(sweep::parse_vary_argument(text));
    } catch (const std::exception& e) {
      problems.push_back(e.what());
    }
  }
  const std::optional<sweep::SweepInput> input =
      sweep::load_sweep_input(options.job_path, arguments, options.allow_outside, problems);
  if (!input) return bad_input(problems);
  const Job& job = input->job;
  const sweep::BaseJob& base = input->base;
  const std::vector<sweep::Vary>& varies = input->varies;
  std::vector<sweep::Variant> variants;
  try {
    variants = sweep::make_variants(varies, options.zip);
  } catch (const sweep::VaryError& e) {
    problems.push_back(e.what());
    return bad_input(problems);
  }
  const bool file_key_varied = input->file_key_varied;
  const fs::path dir =
      options.output_dir.empty() ? default_output(options.job_path) : fs::path(options.output_dir);
  if (!options.emit.empty()) return emit_sweep(options, *input, variants, dir);

  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) {
    fmt::print(stderr, "wiresim: error: cannot find the wiresim executable (/proc/self/exe): {}\n",
               ec.message());
    return kExitOutputError;
  }
  StagedDirectory staged(dir, sweep_staging(job.path));
  if (staged.restored_interrupted()) {
    fmt::print(stderr,
               "wiresim: note: {} is the previous output again (a sweep was killed while it "
               "replaced it)\n",
               dir.string());
  }

  sweep::SweepResult result;
  result.job_name = job.name;
  result.job_file = options.job_path;
  result.zip = options.zip;
  result.varies = varies;
  result.parallel = options.jobs > 0 ? options.jobs : sweep::available_cores();
  // The variants name the job's files by absolute paths outside their own folder; the sweep
  // checked them against the job's folder (load_job above, and each variant whose file names
  // vary below), so the runs may read them.
  const bool allow_outside = options.allow_outside || !job.files.empty() || file_key_varied;

  std::vector<sweep::ProcessTask> tasks;
  std::vector<std::size_t> task_variant;  // the variant of each task
  for (const sweep::Variant& variant : variants) {
    sweep::VariantResult v;
    v.id = variant.id;
    v.values = variant.values;
    v.job_file = "variants/" + variant.id + ".yaml";
    v.run_dir = "runs/" + variant.id;
    const std::string text = sweep::variant_yaml(base, varies, variant);
    staged.write_file(v.job_file, text);
    bool run = true;
    if (file_key_varied) {
      // A varied file name must follow the job folder's rule like the job's own names.
      const std::string log =
          sweep::check_variant(*input, text, v.job_file, options.allow_outside).diagnostics;
      if (!log.empty()) {
        staged.write_file(v.run_dir + "/log.txt",
                          log +
                              "wiresim: the variant was rejected before its run (its file "
                              "names must lie in the job's folder tree)\n");
        v.process.started = true;
        v.process.exit_code = kExitBadInput;
        run = false;
      }
    }
    if (run) {
      tasks.push_back(
          sweep::variant_task(exe, staged.path(), variant.id, options.no_render, allow_outside));
      task_variant.push_back(result.variants.size());
    }
    result.variants.push_back(std::move(v));
  }
  fs::create_directories(staged.path() / "runs", ec);
  if (ec) throw OutputError(staged.path() / "runs", "create the folder", ec.message());

  if (!options.quiet) {
    fmt::print(stderr, "sweep: {} variant(s) of {}, {} at a time, output {}\n", variants.size(),
               options.job_path, result.parallel, dir.string());
  }
  std::size_t done = result.variants.size() - tasks.size();
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<sweep::ProcessOutcome> outcomes = sweep::run_processes(
      tasks, result.parallel, [&](std::size_t index, const sweep::ProcessOutcome& outcome) {
        ++done;
        if (options.quiet) return;
        const sweep::VariantResult& v = result.variants[task_variant[index]];
        fmt::print(stderr, "sweep: [{}/{}] {} {}: {} in {:.1f} s\n", done, result.variants.size(),
                   v.id, values_text(varies, v), verdict_word(sweep::verdict_of(outcome)),
                   outcome.seconds);
      });
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    sweep::VariantResult& v = result.variants[task_variant[t]];
    v.process = outcomes[t];
    sweep::keep_variant_log(tasks[t], staged.path() / v.run_dir);
  }
  for (sweep::VariantResult& v : result.variants) {
    v.verdict = sweep::verdict_of(v.process);
    sweep::read_run(staged.path() / v.run_dir, v);
  }

  return write_and_report(staged, result, dir, "sweep", false);
}

namespace {

fs::path executable_path() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "wiresim";
  return exe;
}

// `--emit`: the variants validated and written with the plan and the file of the CI system or
// Slurm, nothing run. 0 every variant valid, 1 some invalid (left out of the jobs, in the plan),
// 2 bad input.
int emit_sweep(const SweepOptions& options, const sweep::SweepInput& input,
               const std::vector<sweep::Variant>& variants, const fs::path& dir) {
  sweep::SweepPlan plan;
  plan.job_name = input.job.name;
  plan.job_file = options.job_path;
  plan.zip = options.zip;
  plan.no_render = options.no_render;
  plan.varies = input.varies;
  // The variant files name the job's files relative to their own folder: the runners check out
  // the project at a path of their own.
  const fs::path final_dir = fs::weakly_canonical(fs::absolute(dir));
  const fs::path variants_dir = final_dir / "variants";
  std::vector<std::string> texts;
  for (const sweep::Variant& variant : variants) {
    sweep::PlanVariant pv;
    pv.id = variant.id;
    pv.values = variant.values;
    const std::string file = "variants/" + variant.id + ".yaml";
    // Checked as the sweep checks it (absolute file names, the job folder's rule), and its
    // validated job's fingerprint, by which `sweep merge` knows its run.
    const sweep::VariantCheck check = sweep::check_variant(
        input, sweep::variant_yaml(input.base, input.varies, variant), file, options.allow_outside);
    if (check.job) {
      pv.fingerprint = sweep::job_fingerprint(job_document(*check.job));
    } else {
      pv.valid = false;
      pv.diagnostics = check.diagnostics;
    }
    texts.push_back(sweep::variant_yaml(input.base, input.varies, variant, variants_dir));
    plan.variants.push_back(std::move(pv));
  }
  sweep::seal_plan(plan);
  std::string emitted_name, emitted;
  try {
    if (options.emit == "github") {
      emitted_name = "github-matrix.json";
      emitted = sweep::github_matrix(plan);
    } else if (options.emit == "gitlab") {
      emitted_name = "gitlab-ci.yml";
      emitted = sweep::gitlab_include(plan, dir.lexically_normal().generic_string());
    } else {
      emitted_name = "sweep.sbatch";
      emitted = sweep::slurm_script(plan, final_dir, executable_path());
    }
  } catch (const sweep::PlanError& e) {
    return bad_input({e.what()});
  }

  StagedDirectory staged(dir, sweep_staging(input.job.path));
  for (std::size_t i = 0; i < variants.size(); ++i) {
    staged.write_file("variants/" + variants[i].id + ".yaml", texts[i]);
  }
  staged.write_file("plan.json", sweep::plan_json(plan).dump(1) + "\n");
  staged.write_file("run-variant.sh", sweep::run_variant_script(plan));
  std::error_code ec;
  fs::permissions(staged.path() / "run-variant.sh",
                  fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  staged.write_file(emitted_name, emitted);
  fs::create_directories(staged.path() / "runs", ec);  // where the runs (and Slurm's logs) go
  if (ec) throw OutputError(staged.path() / "runs", "create the folder", ec.message());
  staged.commit();

  const std::vector<std::string> ids = sweep::runnable_ids(plan);
  const std::size_t invalid = plan.variants.size() - ids.size();
  fmt::print("{}: sweep of {} ({}) emitted for {}, nothing run\n", plan.job_name, plan.job_file,
             options.zip ? "values pairwise" : "grid", options.emit);
  for (const sweep::PlanVariant& v : plan.variants) {
    fmt::print("  {}  {}  {}\n", v.id, sweep::values_label(plan, v),
               v.valid ? "valid" : "INVALID: " + v.diagnostics.substr(0, v.diagnostics.find('\n')));
  }
  fmt::print("  variants           {} to run{}\n", ids.size(),
             invalid > 0 ? fmt::format(", {} invalid (left out; merge shows them)", invalid) : "");
  fmt::print("  {:<18} {}\n",
             options.emit == "github"   ? "matrix"
             : options.emit == "gitlab" ? "gitlab include"
                                        : "sbatch script",
             (dir / emitted_name).string());
  fmt::print("  run one            sh {} ID\n", (dir / "run-variant.sh").string());
  fmt::print("  then               wiresim sweep merge {} RUN_DIRS...\n", dir.string());
  if (invalid > 0) {
    fmt::print(stderr, "wiresim: {} variant(s) are invalid (see {})\n", invalid,
               (dir / "plan.json").string());
    return kExitLimitViolated;
  }
  return kExitOk;
}

}  // namespace

int run_sweep_merge(const SweepMergeOptions& options) {
  const auto reject = [](const std::vector<std::string>& problems) {
    for (const std::string& p : problems) fmt::print(stderr, "{}\n", p);
    fmt::print(stderr, "wiresim: the merge was rejected; nothing was written\n");
    return kExitBadInput;
  };
  const fs::path dir(options.dir);
  sweep::SweepPlan plan;
  try {
    plan = sweep::read_plan(dir / "plan.json");
  } catch (const sweep::PlanError& e) {
    return reject({e.what()});
  }
  std::vector<std::string> problems;
  if (options.run_dirs.empty()) {
    problems.push_back(fmt::format("wiresim sweep merge: give the run directories, e.g. {}/runs/v*",
                                   dir.string()));
  }
  std::vector<fs::path> run_dirs(options.run_dirs.begin(), options.run_dirs.end());
  const std::vector<sweep::MergedRun> runs = sweep::identify_runs(plan, dir, run_dirs, problems);
  for (const sweep::PlanVariant& v : plan.variants) {
    if (!fs::is_regular_file(dir / "variants" / (v.id + ".yaml"))) {
      problems.push_back(
          fmt::format("{}: missing; {} is not complete as `wiresim sweep --emit` "
                      "wrote it",
                      (dir / "variants" / (v.id + ".yaml")).string(), dir.string()));
    }
  }
  if (!problems.empty()) return reject(problems);

  const fs::path out = options.output_dir.empty() ? dir : fs::path(options.output_dir);
  StagedDirectory staged(out, StagingOptions{});
  // The emitted files, then the runs under runs/<id>/ as a local sweep has them.
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name == "runs" || name == "sweep.json" || name == "sweep.csv" || name == "junit.xml" ||
        name == "index.html" || name == kOutputMarkerName || e.is_symlink()) {
      continue;
    }
    if (e.is_directory()) {
      sweep::copy_tree(e.path(), staged.path() / name);
    } else if (e.is_regular_file()) {
      std::error_code ec;
      fs::copy_file(e.path(), staged.path() / name, ec);
      if (ec) throw OutputError(staged.path() / name, "copy", ec.message());
    }
  }
  sweep::SweepResult result;
  result.job_name = plan.job_name;
  result.job_file = plan.job_file;
  result.zip = plan.zip;
  result.varies = plan.varies;
  result.parallel = static_cast<int>(runs.size());
  std::size_t next = 0;
  for (std::size_t i = 0; i < plan.variants.size(); ++i) {
    const sweep::PlanVariant& pv = plan.variants[i];
    sweep::VariantResult v;
    v.id = pv.id;
    v.values = pv.values;
    v.job_file = "variants/" + pv.id + ".yaml";
    v.run_dir = "runs/" + pv.id;
    if (!pv.valid) {
      staged.write_file(v.run_dir + "/log.txt",
                        pv.diagnostics +
                            "wiresim: the variant was rejected when the sweep was "
                            "emitted; it was not run\n");
      v.process.started = true;
      v.process.exit_code = kExitBadInput;
    } else if (next < runs.size() && runs[next].variant == i) {
      sweep::copy_tree(runs[next].dir, staged.path() / v.run_dir);
      v.process = runs[next].process;
      result.seconds += v.process.seconds;
      ++next;
    } else {
      v.process.error = "not run: no run directory of it was given to `wiresim sweep merge`";
    }
    v.verdict = sweep::verdict_of(v.process);
    sweep::read_run(staged.path() / v.run_dir, v);
    result.variants.push_back(std::move(v));
  }
  return write_and_report(staged, result, out, "merged sweep", true);
}

}  // namespace wiresim
