// `wiresim sweep JOB.yaml --vary PATH=VALUES … [-o DIR] [-j N]`: one job varied over a grid of
// values (or pairwise with --zip). Every variant is a complete job file in DIR/variants/, run as
// its own `wiresim run` process (N at a time) into DIR/runs/<id>/; the table of all variants is
// DIR/index.html, sweep.json, sweep.csv and junit.xml. DIR is written atomically like a run's.
// Exit 0 every variant passed, 1 a variant violated a limit, was invalid or failed, 2 bad input
// (the job, a --vary; nothing run), 4 the output cannot be written. docs/sweeps.md.
#include <chrono>
#include <filesystem>
#include <fstream>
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
#include "sim/output_dir.h"
#include "sim/output_error.h"
#include "sweep/process_pool.h"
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

}  // namespace

int run_sweep(const SweepOptions& options) {
  std::vector<std::string> problems;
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
  std::vector<sweep::VaryArgument> arguments;
  for (const std::string& text : options.vary) {
    try {
      arguments.push_back(sweep::parse_vary_argument(text));
    } catch (const std::exception& e) {
      problems.push_back(e.what());
    }
  }
  // The job itself, with every check `run` makes: a job that is bad for every variant is bad
  // input, not a sweep of failures.
  Job job;
  try {
    job = load_job(options.job_path, LoadOptions{options.allow_outside});
  } catch (const JobError& e) {
    problems.push_back(e.what());
    return bad_input(problems);
  }
  if (!problems.empty()) return bad_input(problems);

  sweep::BaseJob base;
  base.path = options.job_path;
  base.folder = fs::absolute(job.path).parent_path();
  base.files = job.files;
  try {
    // load_job read and guarded this file (size, depth, aliases) a moment ago.
    base.tree = YAML::Load(read_regular_file(options.job_path, std::size_t{64} << 20));
  } catch (const std::exception& e) {
    problems.push_back(
        fmt::format("{}: cannot read the job file again: {}", options.job_path, e.what()));
    return bad_input(problems);
  }
  std::vector<sweep::Vary> varies;
  for (const sweep::VaryArgument& argument : arguments) {
    try {
      varies.push_back(sweep::check_vary(base.tree, argument, options.job_path));
    } catch (const sweep::KeyPathError& e) {
      problems.push_back(format_diagnostic(JobDiagnostic{e.where(), e.what()}));
    } catch (const sweep::VaryError& e) {
      problems.push_back(e.what());
    }
  }
  if (!problems.empty()) return bad_input(problems);
  std::vector<sweep::Variant> variants;
  try {
    variants = sweep::make_variants(varies, options.zip);
  } catch (const sweep::VaryError& e) {
    problems.push_back(e.what());
    return bad_input(problems);
  }
  bool file_key_varied = false;
  for (const sweep::Vary& v : varies) file_key_varied |= sweep::is_file_key(base, v.indexed_path);

  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) {
    fmt::print(stderr, "wiresim: error: cannot find the wiresim executable (/proc/self/exe): {}\n",
               ec.message());
    return kExitOutputError;
  }
  const fs::path dir =
      options.output_dir.empty() ? default_output(options.job_path) : fs::path(options.output_dir);
  StagingOptions staging;
  staging.protected_dirs.push_back(
      {fs::absolute(job.path).parent_path(), "the folder of the job file"});
  StagedDirectory staged(dir, staging);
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
      try {
        (void)parse_job(text, job.path, LoadOptions{options.allow_outside});
      } catch (const JobError& e) {
        // The lines and columns are the variant file's: name it.
        std::string log;
        for (JobDiagnostic d : e.diagnostics()) {
          if (d.mark.file == job.path.string()) d.mark.file = v.job_file;
          log += format_diagnostic(d) + "\n";
        }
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
      sweep::ProcessTask task;
      task.argv = {exe.string(), "run", v.job_file, "-o", v.run_dir, "-q"};
      if (options.no_render) task.argv.push_back("--no-render");
      if (allow_outside) task.argv.push_back("--allow-outside");
      task.cwd = fs::absolute(staged.path());
      // Beside the run's folder, which the run creates and replaces as a whole.
      task.log = task.cwd / "runs" / ("." + variant.id + ".log");
      tasks.push_back(std::move(task));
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
    // The log goes into the run's folder (created when the run wrote none: an invalid job).
    const fs::path run_dir = staged.path() / v.run_dir;
    fs::create_directories(run_dir, ec);
    if (ec) throw OutputError(run_dir, "create the folder", ec.message());
    fs::rename(tasks[t].log, run_dir / "log.txt", ec);
    if (ec && fs::exists(tasks[t].log))
      throw OutputError(run_dir / "log.txt", "write", ec.message());
  }
  for (sweep::VariantResult& v : result.variants) {
    v.verdict = sweep::verdict_of(v.process);
    sweep::read_run(staged.path() / v.run_dir, v);
  }

  staged.write_file("sweep.json", reports::sweep_json(result).dump(
                                      1, ' ', false, nlohmann::json::error_handler_t::replace) +
                                      "\n");
  staged.write_file("sweep.csv", reports::sweep_csv(result));
  staged.write_file("junit.xml", reports::sweep_junit_xml(result));
  staged.write_file("index.html", reports::sweep_index_html(result));
  staged.commit();

  fmt::print("{}: sweep of {} ({})\n", job.name, options.job_path,
             options.zip ? "values pairwise" : "grid");
  for (const sweep::VariantResult& v : result.variants) {
    fmt::print("  {}  {}  {}\n", v.id, values_text(varies, v), result_text(v));
  }
  const sweep::VerdictCounts counts = sweep::count_verdicts(result);
  fmt::print("  variants           {}\n", sweep::describe(counts));
  fmt::print("  wall time          {:.1f} s ({} at a time)\n", result.seconds, result.parallel);
  fmt::print("  results            {} (open index.html)\n", dir.string());
  if (counts.passed != static_cast<int>(result.variants.size())) {
    fmt::print(stderr, "wiresim: not every variant passed (see {})\n",
               (dir / "index.html").string());
    return kExitLimitViolated;
  }
  return kExitOk;
}

}  // namespace wiresim
