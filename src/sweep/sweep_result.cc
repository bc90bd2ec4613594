#include "sweep/sweep_result.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace wiresim::sweep {
namespace {

std::optional<double> optional_number(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

std::string text(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// The lines of the log that say why: those with "error" or the job's diagnostics
// (FILE:LINE:COL: …), at most a few, else its last non-empty line.
std::string log_message(const std::filesystem::path& log) {
  std::ifstream in(log);
  if (!in) return "";
  std::string line, last, found;
  int lines = 0;
  while (std::getline(in, line) && lines < 100000) {
    ++lines;
    if (line.empty()) continue;
    last = line;
    const bool diagnostic = line.find(".yaml:") != std::string::npos;
    if (line.rfind("wiresim: error:", 0) == 0 || diagnostic) {
      if (found.size() < 2000) found += (found.empty() ? "" : "\n") + line;
    }
  }
  return found.empty() ? last : found;
}

}  // namespace

Verdict verdict_of(const ProcessOutcome& outcome) {
  if (!outcome.started || outcome.signal != 0) return Verdict::kCrashed;
  switch (outcome.exit_code) {
    case 0:
      return Verdict::kPassed;
    case 1:
      return Verdict::kLimitViolated;
    case 2:
      return Verdict::kInvalid;
    case 3:
      return Verdict::kSolverFailure;
    case 4:
      return Verdict::kOutputError;
    default:
      return Verdict::kCrashed;
  }
}

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPassed:
      return "passed";
    case Verdict::kLimitViolated:
      return "limit_violated";
    case Verdict::kInvalid:
      return "invalid";
    case Verdict::kSolverFailure:
      return "solver_failure";
    case Verdict::kOutputError:
      return "output_error";
    case Verdict::kCrashed:
      break;
  }
  return "crashed";
}

void read_run(const std::filesystem::path& run_dir, VariantResult& variant) {
  variant.has_report = false;
  variant.checks.clear();
  variant.worst_margin.reset();
  variant.worst_check.clear();
  const std::filesystem::path report = run_dir / "report.json";
  std::ifstream in(report);
  if (in) {
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      variant.report_status = text(j, "status");
      variant.failure = text(j, "failure");
      for (const nlohmann::json& c : j.at("checks")) {
        CheckResult check;
        check.cable = text(c, "cable");
        check.limit = text(c, "limit");
        check.unit = text(c, "unit");
        check.status = text(c, "status");
        check.limit_value = optional_number(c, "limit_value").value_or(0.0);
        check.worst_value = optional_number(c, "worst_value");
        check.margin = optional_number(c, "margin");
        check.step = static_cast<int>(optional_number(c, "step").value_or(-1.0));
        check.time = optional_number(c, "time").value_or(0.0);
        check.s = optional_number(c, "s").value_or(0.0);
        check.where = text(c, "where");
        check.reason = text(c, "reason");
        if (check.margin && (!variant.worst_margin || *check.margin < *variant.worst_margin)) {
          variant.worst_margin = check.margin;
          variant.worst_check = check.cable + " " + check.limit;
        }
        variant.checks.push_back(std::move(check));
      }
      variant.has_report = true;
    } catch (const std::exception& e) {
      variant.checks.clear();
      variant.worst_margin.reset();
      variant.worst_check.clear();
      variant.message = fmt::format("{} is unreadable: {}", report.string(), e.what());
    }
  }
  if (variant.verdict != Verdict::kPassed && variant.message.empty()) {
    variant.message = log_message(run_dir / "log.txt");
    if (!variant.process.error.empty()) variant.message = variant.process.error;
    if (variant.process.signal != 0) {
      variant.message = fmt::format("ended by signal {}", variant.process.signal) +
                        (variant.message.empty() ? "" : ": " + variant.message);
    }
  }
}

VerdictCounts count_verdicts(const SweepResult& result) {
  VerdictCounts c;
  for (const VariantResult& v : result.variants) {
    switch (v.verdict) {
      case Verdict::kPassed:
        ++c.passed;
        break;
      case Verdict::kLimitViolated:
        ++c.limit_violated;
        break;
      case Verdict::kInvalid:
        ++c.invalid;
        break;
      case Verdict::kSolverFailure:
        ++c.solver_failure;
        break;
      case Verdict::kOutputError:
        ++c.output_error;
        break;
      case Verdict::kCrashed:
        ++c.crashed;
        break;
    }
  }
  return c;
}

std::string describe(const VerdictCounts& c) {
  const int all =
      c.passed + c.limit_violated + c.invalid + c.solver_failure + c.output_error + c.crashed;
  std::string out = fmt::format("{} variant{}: {} passed", all, all == 1 ? "" : "s", c.passed);
  if (c.limit_violated > 0) out += fmt::format(", {} violated a limit", c.limit_violated);
  if (c.invalid > 0) out += fmt::format(", {} invalid", c.invalid);
  if (c.solver_failure > 0) out += fmt::format(", {} solver failure", c.solver_failure);
  if (c.output_error > 0) out += fmt::format(", {} output error", c.output_error);
  if (c.crashed > 0) out += fmt::format(", {} crashed", c.crashed);
  return out;
}

std::vector<CheckKey> check_keys(const SweepResult& result) {
  std::vector<CheckKey> keys;
  for (const VariantResult& v : result.variants) {
    for (const CheckResult& c : v.checks) {
      bool seen = false;
      for (const CheckKey& k : keys) seen = seen || (k.cable == c.cable && k.limit == c.limit);
      if (!seen) keys.push_back(CheckKey{c.cable, c.limit, c.unit});
    }
  }
  return keys;
}

const CheckResult* find_check(const VariantResult& variant, const CheckKey& key) {
  for (const CheckResult& c : variant.checks) {
    if (c.cable == key.cable && c.limit == key.limit) return &c;
  }
  return nullptr;
}

}  // namespace wiresim::sweep
