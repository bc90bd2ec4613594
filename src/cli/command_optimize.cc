// `wiresim optimize JOB.yaml --vary PATH=MIN:MAX [--vary …] --objective worst_margin|length
// --subject-to all_limits`: searches the ranges for the best variant, every evaluation a full
// `wiresim run` of a variant job written as the sweep writes them (DIR/variants/eNNN.yaml,
// DIR/runs/eNNN/). One variable: bisection on pass/fail (length) or golden section
// (worst_margin); 2 to 4: Nelder–Mead in the box of the ranges (sweep/search.h). Nothing is
// warm-started: each run solves its job from the start. Exit 0 a passing best was found, 1 none
// passes, 2 bad input (nothing run), 4 the output cannot be written. docs/sweeps.md.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "job/load_job.h"
#include "sim/job_json.h"
#include "sim/output_dir.h"
#include "sim/output_error.h"
#include "sweep/merge.h"
#include "sweep/process_pool.h"
#include "sweep/search.h"
#include "sweep/sweep_input.h"
#include "sweep/sweep_result.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;
using sweep::Verdict;

constexpr std::size_t kMaxVariables = 4;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

int bad_input(const std::vector<std::string>& problems) {
  for (const std::string& p : problems) fmt::print(stderr, "{}\n", p);
  fmt::print(stderr, "wiresim: the optimisation was rejected; nothing was run or written\n");
  return kExitBadInput;
}

struct Range {
  double min = 0.0, max = 0.0, tolerance = 0.0;
  std::string unit;  // of the job's value: "m", "mm", … or ""
};

struct Evaluation {
  std::string id;
  std::vector<double> x;
  sweep::VariantResult result;
  bool passed = false;
  double objective = kInfinity;  // what the search minimises
};

class Optimizer {
 public:
  Optimizer(const OptimizeOptions& options, const sweep::SweepInput& input,
            std::vector<Range> ranges, StagedDirectory& staged, fs::path exe)
      : options_(options),
        input_(input),
        ranges_(std::move(ranges)),
        staged_(staged),
        exe_(std::move(exe)) {}

  // Runs the points not run before (a point is its values as written: the same text is the
  // same job), `parallel` at a time; returns their evaluations' indexes in order.
  std::vector<std::size_t> evaluate(const std::vector<sweep::Point>& points) {
    std::vector<std::size_t> out;
    std::vector<sweep::ProcessTask> tasks;
    std::vector<std::size_t> fresh;
    for (const sweep::Point& x : points) {
      std::vector<std::string> values;
      std::string key;
      for (double xi : x) {
        values.push_back(sweep::format_number(xi));
        key += values.back() + ";";
      }
      const auto known = index_.find(key);
      if (known != index_.end()) {
        out.push_back(known->second);
        continue;
      }
      Evaluation e;
      e.id = fmt::format("e{:03}", history_.size());
      for (const std::string& v : values) e.x.push_back(std::stod(v));
      e.result.id = e.id;
      e.result.values = values;
      e.result.job_file = "variants/" + e.id + ".yaml";
      e.result.run_dir = "runs/" + e.id;
      staged_.write_file(e.result.job_file, sweep::variant_yaml(input_.base, input_.varies,
                                                                sweep::Variant{e.id, values}));
      // The variants name the job's files absolutely, outside their folder.
      tasks.push_back(sweep::variant_task(exe_, staged_.path(), e.id, options_.no_render,
                                          options_.allow_outside || !input_.job.files.empty()));
      index_[key] = history_.size();
      fresh.push_back(history_.size());
      out.push_back(history_.size());
      history_.push_back(std::move(e));
    }
    if (tasks.empty()) return out;
    std::error_code ec;
    fs::create_directories(staged_.path() / "runs", ec);
    if (ec) throw OutputError(staged_.path() / "runs", "create the folder", ec.message());
    const int parallel = options_.jobs > 0 ? options_.jobs : sweep::available_cores();
    const std::vector<sweep::ProcessOutcome> outcomes = sweep::run_processes(tasks, parallel);
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      Evaluation& e = history_[fresh[t]];
      e.result.process = outcomes[t];
      const fs::path run_dir = staged_.path() / e.result.run_dir;
      sweep::keep_variant_log(tasks[t], run_dir);
      e.result.verdict = sweep::verdict_of(e.result.process);
      sweep::read_run(run_dir, e.result);
      e.passed = e.result.verdict == Verdict::kPassed;
      e.objective = objective_of(e);
      if (!options_.quiet) {
        fmt::print(stderr, "optimize: {} {}: {}{} in {:.1f} s\n", e.id, label(e),
                   sweep::verdict_name(e.result.verdict),
                   e.result.worst_margin
                       ? fmt::format(", worst margin {:.2f} %", 100.0 * *e.result.worst_margin)
                       : "",
                   e.result.process.seconds);
      }
    }
    return out;
  }

  [[nodiscard]] std::string label(const Evaluation& e) const {
    std::string out;
    for (std::size_t i = 0; i < e.result.values.size(); ++i) {
      out += fmt::format("{}{}={}", i == 0 ? "" : " ", input_.varies[i].path, e.result.values[i]);
    }
    return out;
  }

  // The value the search minimises. worst_margin: minus the worst margin (a run without one is
  // the worst there is). length: for Nelder–Mead the first variable scaled to [0, 1] when every
  // limit passes, else 1 + how far the worst margin lies below zero, so that every passing
  // point beats every failing one.
  [[nodiscard]] double objective_of(const Evaluation& e) const {
    const std::optional<double>& m = e.result.worst_margin;
    if (options_.objective == "worst_margin") return m ? -*m : kInfinity;
    const Range& r = ranges_[0];
    if (e.passed) return (e.x[0] - r.min) / (r.max - r.min);
    return 1.0 + (m ? std::max(0.0, -*m) : 1.0);
  }

  [[nodiscard]] const std::vector<Evaluation>& history() const { return history_; }
  [[nodiscard]] const std::vector<Range>& ranges() const { return ranges_; }

 private:
  const OptimizeOptions& options_;
  const sweep::SweepInput& input_;
  std::vector<Range> ranges_;
  StagedDirectory& staged_;
  fs::path exe_;
  std::vector<Evaluation> history_;
  std::map<std::string, std::size_t> index_;
};

nlohmann::json optional_json(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

nlohmann::json evaluation_json(const sweep::SweepInput& input, const Evaluation& e) {
  nlohmann::json values = nlohmann::json::object();
  for (std::size_t i = 0; i < e.x.size(); ++i) values[input.varies[i].path] = e.x[i];
  return {{"id", e.id},
          {"values", values},
          {"job_file", e.result.job_file},
          {"run_dir", e.result.run_dir},
          {"verdict", sweep::verdict_name(e.result.verdict)},
          {"exit_code", e.result.process.started && e.result.process.signal == 0
                            ? nlohmann::json(e.result.process.exit_code)
                            : nlohmann::json(nullptr)},
          {"passed", e.passed},
          {"worst_margin", optional_json(e.result.worst_margin)},
          {"worst_check", e.result.worst_check},
          {"objective",
           std::isfinite(e.objective) ? nlohmann::json(e.objective) : nlohmann::json(nullptr)},
          {"seconds", e.result.process.seconds},
          {"message", e.passed ? "" : e.result.message}};
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

int run_optimize(const OptimizeOptions& options) {
  std::vector<std::string> problems;
  if (options.vary.empty() || options.vary.size() > kMaxVariables) {
    problems.push_back(
        fmt::format("wiresim optimize: give 1 to {} --vary PATH=MIN:MAX (got {}), e.g. --vary "
                    "cables[0].length=3800:4400",
                    kMaxVariables, options.vary.size()));
  }
  if (options.objective != "worst_margin" && options.objective != "length") {
    problems.push_back(fmt::format(
        "--objective '{}': unknown; give worst_margin (the variant with the largest worst "
        "margin) or length (the smallest value of the first --vary that passes every limit)",
        options.objective));
  }
  if (options.subject_to != "all_limits") {
    problems.push_back(
        fmt::format("--subject-to '{}': unknown; the one constraint is all_limits "
                    "(every limit of the job passes)",
                    options.subject_to));
  }
  if (!std::isfinite(options.tolerance) || options.tolerance < 0.0) {
    problems.push_back(
        fmt::format("--tolerance {}: must be a finite number > 0 (0 or none: the "
                    "default)",
                    options.tolerance));
  }
  if (options.jobs < 0 || options.max_runs < 0) {
    problems.push_back("-j and --max-runs must be >= 1 (0 or none: the default)");
  }
  // PATH=MIN:MAX, checked as a sweep's --vary PATH=MIN,MAX (the key, a number) and then as a
  // range.
  std::vector<sweep::VaryArgument> arguments;
  std::vector<std::pair<double, double>> bounds;
  for (const std::string& text : options.vary) {
    try {
      sweep::VaryArgument a = sweep::parse_vary_argument(text);
      const std::string& v = a.values_text;
      const std::size_t colon = v.find(':');
      const std::optional<double> lo =
          colon == std::string::npos ? std::nullopt : sweep::parse_number(v.substr(0, colon));
      const std::optional<double> hi =
          colon == std::string::npos ? std::nullopt : sweep::parse_number(v.substr(colon + 1));
      if (!lo || !hi) {
        problems.push_back(fmt::format(
            "--vary {}: '{}' is not a range MIN:MAX of two numbers (e.g. {}=3800:4400); "
            "optimize searches between them",
            a.path.text, v, a.path.text));
        continue;
      }
      a.values_text = sweep::format_number(*lo) + "," + sweep::format_number(*hi);
      arguments.push_back(std::move(a));
      bounds.emplace_back(*lo, *hi);
    } catch (const std::exception& e) {
      problems.push_back(e.what());
    }
  }
  const std::optional<sweep::SweepInput> input =
      sweep::load_sweep_input(options.job_path, arguments, options.allow_outside, problems);
  if (!input) return bad_input(problems);
  // The keys must be numbers, the ranges not empty.
  const nlohmann::ordered_json document = job_document(input->job);
  std::vector<Range> ranges;
  for (std::size_t i = 0; i < input->varies.size(); ++i) {
    const sweep::Vary& v = input->varies[i];
    const sweep::ResolvedKey key = sweep::resolve_key_path(
        input->base.tree, sweep::parse_key_path(v.indexed_path), options.job_path);
    const YAML::Mark m = key.node.Mark();
    const SourceMark where{options.job_path, m.is_null() ? 0 : m.line + 1,
                           m.is_null() ? 0 : m.column + 1, v.indexed_path};
    const auto fail = [&](const std::string& why) {
      problems.push_back(
          format_diagnostic(JobDiagnostic{where, fmt::format("--vary {}: {}", v.path, why)}));
    };
    if (v.type != sweep::ScalarType::kNumber) {
      fail(fmt::format("optimize varies a number, but {} is {}", v.indexed_path,
                       sweep::describe_node(key.node)));
      continue;
    }
    Range r;
    r.min = bounds[i].first;
    r.max = bounds[i].second;
    if (!(r.min < r.max)) {
      fail(fmt::format("the range {}:{} is empty: MIN must be less than MAX ({} is {} in the job)",
                       sweep::format_number(r.min), sweep::format_number(r.max), v.indexed_path,
                       v.job_value));
      continue;
    }
    r.unit = job_value_unit(document, v.indexed_path);
    if (options.tolerance > 0.0) {
      r.tolerance = options.tolerance;
    } else if (r.unit == "m" || r.unit == "mm") {
      r.tolerance = r.unit == "mm" ? 1.0 : 1e-3;  // 1 mm
    } else {
      r.tolerance = (r.max - r.min) / 1000.0;
    }
    if (r.tolerance >= r.max - r.min) {
      fail(
          fmt::format("the tolerance {} is not smaller than the range {}:{}; give a wider range "
                      "or --tolerance",
                      sweep::format_number(r.tolerance), sweep::format_number(r.min),
                      sweep::format_number(r.max)));
      continue;
    }
    ranges.push_back(r);
  }
  if (!problems.empty()) return bad_input(problems);

  const std::size_t n = ranges.size();
  const char* method = n > 1                           ? "nelder_mead"
                       : options.objective == "length" ? "bisection"
                                                       : "golden_section";
  const int max_runs = options.max_runs > 0 ? options.max_runs : (n > 1 ? 80 : 40);
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) {
    fmt::print(stderr, "wiresim: error: cannot find the wiresim executable (/proc/self/exe): {}\n",
               ec.message());
    return kExitOutputError;
  }
  const fs::path dir =
      options.output_dir.empty()
          ? fs::path("out") / (fs::path(options.job_path).stem().string() + "_optimize")
          : fs::path(options.output_dir);
  StagingOptions staging;
  staging.protected_dirs.push_back(
      {fs::absolute(input->job.path).parent_path(), "the folder of the job file"});
  StagedDirectory staged(dir, staging);
  Optimizer opt(options, *input, ranges, staged, exe);
  if (!options.quiet) {
    fmt::print(stderr, "optimize: {} of {} by {}, at most {} runs, output {}\n", options.objective,
               options.job_path, method, max_runs, dir.string());
  }
  const auto t0 = std::chrono::steady_clock::now();
  bool converged = false;
  std::string bracket;  // what the search ended with, for the summary
  if (n == 1 && options.objective == "length") {
    const sweep::BisectionResult b = sweep::bisect_pass_fail(
        [&](const std::vector<double>& xs) {
          std::vector<sweep::Point> points;
          for (double x : xs) points.push_back({x});
          std::vector<bool> out;
          for (std::size_t k : opt.evaluate(points)) out.push_back(opt.history()[k].passed);
          return out;
        },
        ranges[0].min, ranges[0].max, ranges[0].tolerance, max_runs);
    converged = b.converged;
    if (b.found && b.best > ranges[0].min) {
      bracket = fmt::format("passes at {}, fails at {} (apart {})", sweep::format_number(b.best),
                            sweep::format_number(b.below), sweep::format_number(b.best - b.below));
    } else if (b.found) {
      bracket = "passes at MIN already";
    } else {
      bracket = "fails at MAX: no value in the range passes";
    }
  } else {
    const sweep::BatchFunction f = [&](const std::vector<sweep::Point>& points) {
      std::vector<double> out;
      std::vector<sweep::Point> inside;
      std::vector<std::size_t> where;
      for (const sweep::Point& u : points) {
        bool in = true;
        sweep::Point x(n);
        for (std::size_t i = 0; i < n; ++i) {
          in = in && u[i] >= 0.0 && u[i] <= 1.0;
          x[i] = ranges[i].min + u[i] * (ranges[i].max - ranges[i].min);
        }
        where.push_back(in ? inside.size() : SIZE_MAX);
        if (in) inside.push_back(x);
      }
      const std::vector<std::size_t> done = opt.evaluate(inside);
      for (std::size_t w : where) {
        out.push_back(w == SIZE_MAX ? kInfinity : opt.history()[done[w]].objective);
      }
      return out;
    };
    double x_tol = 1.0;
    for (const Range& r : ranges) x_tol = std::min(x_tol, r.tolerance / (r.max - r.min));
    sweep::MinimumResult m;
    if (n == 1) {
      m = sweep::golden_section(f, 0.0, 1.0, x_tol, max_runs);
    } else {
      m = sweep::nelder_mead(f, sweep::Point(n, 0.5), sweep::Point(n, 0.25),
                             sweep::NelderMeadOptions{x_tol, max_runs});
    }
    converged = m.converged;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // The best: the passing evaluation with the smallest objective (the first of equal ones);
  // when none passes, the smallest objective of all, reported as failing.
  const std::vector<Evaluation>& history = opt.history();
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < history.size(); ++k) {
    const Evaluation& e = history[k];
    if (!best) {
      best = k;
      continue;
    }
    const Evaluation& b = history[*best];
    if (e.passed != b.passed ? e.passed : e.objective < b.objective) best = k;
  }
  const bool passed = best && history[*best].passed;

  nlohmann::json varied = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) {
    varied.push_back({{"path", input->varies[i].path},
                      {"key", input->varies[i].indexed_path},
                      {"job_value", input->varies[i].job_value},
                      {"min", ranges[i].min},
                      {"max", ranges[i].max},
                      {"tolerance", ranges[i].tolerance},
                      {"unit", ranges[i].unit}});
  }
  nlohmann::json runs = nlohmann::json::array();
  std::string csv = "id";
  for (const sweep::Vary& v : input->varies) csv += "," + csv_field(v.path);
  csv += ",verdict,exit_code,passed,worst_margin,worst_check,objective\n";
  for (const Evaluation& e : history) {
    runs.push_back(evaluation_json(*input, e));
    csv += e.id;
    for (const std::string& v : e.result.values) csv += "," + v;
    csv += fmt::format(",{},{},{},{},{},{}\n", sweep::verdict_name(e.result.verdict),
                       e.result.process.started && e.result.process.signal == 0
                           ? std::to_string(e.result.process.exit_code)
                           : "",
                       e.passed ? "true" : "false",
                       e.result.worst_margin ? fmt::format("{:.17g}", *e.result.worst_margin) : "",
                       csv_field(e.result.worst_check),
                       std::isfinite(e.objective) ? fmt::format("{:.17g}", e.objective) : "");
  }
  nlohmann::json doc = {
      {"schema", "wiresim.optimize/1"},
      {"job", input->job.name},
      {"job_file", options.job_path},
      {"objective", options.objective},
      {"subject_to", options.subject_to},
      {"method", method},
      {"max_runs", max_runs},
      {"varied", varied},
      {"runs", history.size()},
      {"converged", converged},
      {"passed", passed},
      {"wall_seconds", seconds},
      {"best", best ? evaluation_json(*input, history[*best]) : nlohmann::json(nullptr)},
      {"history", runs}};
  staged.write_file("optimize.json",
                    doc.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  staged.write_file("optimize.csv", csv);
  if (best) {
    const Evaluation& b = history[*best];
    fs::copy_file(staged.path() / b.result.job_file, staged.path() / "best.yaml", ec);
    if (ec) throw OutputError(staged.path() / "best.yaml", "write", ec.message());
    sweep::copy_tree(staged.path() / b.result.run_dir, staged.path() / "best");
  }
  staged.commit();

  fmt::print("{}: optimize {} of {} ({}, subject to {})\n", input->job.name, options.objective,
             options.job_path, method, options.subject_to);
  for (const Evaluation& e : history) {
    fmt::print("  {}  {}  {}{}\n", e.id, opt.label(e), e.passed ? "pass" : "FAIL",
               e.result.worst_margin
                   ? fmt::format(", worst margin {:.2f} % ({})", 100.0 * *e.result.worst_margin,
                                 e.result.worst_check)
                   : fmt::format(" ({})", sweep::verdict_name(e.result.verdict)));
  }
  fmt::print("  runs               {} in {:.1f} s{}\n", history.size(), seconds,
             converged
                 ? fmt::format(" (converged to {})", sweep::format_number(ranges[0].tolerance))
                 : fmt::format(" (stopped after {} points of the search, --max-runs, before the "
                               "tolerance; points outside the ranges and repeats are "
                               "not run)",
                               max_runs));
  if (!bracket.empty()) fmt::print("  search             {}\n", bracket);
  if (best) {
    const Evaluation& b = history[*best];
    fmt::print("  best               {} {} ({}{})\n", b.id, opt.label(b),
               b.passed ? "passes every limit" : "FAILS",
               b.result.worst_margin
                   ? fmt::format(", worst margin {:.2f} %", 100.0 * *b.result.worst_margin)
                   : "");
    fmt::print("  results            {} (best.yaml, best/report.html, optimize.json)\n",
               dir.string());
  }
  if (!passed) {
    fmt::print(stderr, "wiresim: no variant tried passes every limit (see {})\n",
               (dir / "optimize.json").string());
    return kExitLimitViolated;
  }
  return kExitOk;
}

}  // namespace wiresim
