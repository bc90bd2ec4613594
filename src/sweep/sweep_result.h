// What a sweep found: per variant its values, how its run ended and its limit checks as the
// run's report.json gives them. The documents of reports/sweep_documents.h are written from it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep/process_pool.h"
#include "sweep/vary.h"

namespace wiresim::sweep {

// One limit check of a variant's report.json (docs/report-format.md), SI units.
struct CheckResult {
  std::string cable;
  std::string limit;
  std::string unit;
  std::string status;  // "passed", "failed", "not_evaluated"
  double limit_value = 0.0;
  std::optional<double> worst_value;  // null in report.json: none (or +infinity)
  std::optional<double> margin;       // (limit - worst)/limit; negative = violated
  int step = -1;
  double time = 0.0;
  double s = 0.0;
  std::string where;
  std::string reason;
};

// How a variant's run ended, from its exit code (cli/exit_codes.h).
enum class Verdict {
  kPassed,         // exit 0: every limit passed
  kLimitViolated,  // exit 1: a limit violated or not evaluated
  kInvalid,        // exit 2: the variant's job was rejected (nothing run)
  kSolverFailure,  // exit 3
  kOutputError,    // exit 4
  kCrashed,        // any other exit code, a signal, or it did not start
};

[[nodiscard]] Verdict verdict_of(const ProcessOutcome& outcome);
// "passed", "limit_violated", "invalid", "solver_failure", "output_error", "crashed".
[[nodiscard]] const char* verdict_name(Verdict verdict);

struct VariantResult {
  std::string id;
  std::vector<std::string> values;  // one per Vary
  std::string job_file;             // relative to the sweep's folder: variants/<id>.yaml
  std::string run_dir;              // runs/<id>
  ProcessOutcome process;
  Verdict verdict = Verdict::kCrashed;
  bool has_report = false;    // report.json was read
  std::string report_status;  // its "status": "ok" or "failed"
  std::string failure;        // its "failure"
  std::vector<CheckResult> checks;
  std::optional<double> worst_margin;  // the smallest margin of the checks
  std::string worst_check;             // "cable limit" of that margin
  std::string message;  // why it did not pass when there is no check to say so: the log's
                        // first error lines (invalid job, solver failure, …)
};

struct SweepResult {
  std::string job_name;
  std::string job_file;  // as given to `wiresim sweep`
  bool zip = false;
  std::vector<Vary> varies;
  std::vector<VariantResult> variants;
  int parallel = 1;
  double seconds = 0.0;  // wall time of all runs
};

// Fills the report part of a variant from DIR/report.json (a missing or unreadable file leaves
// has_report false and says why in message) and the message from DIR/log.txt when the variant
// has no check to show why it did not pass.
void read_run(const std::filesystem::path& run_dir, VariantResult& variant);

// Counts per verdict, in the order of the enum.
struct VerdictCounts {
  int passed = 0, limit_violated = 0, invalid = 0, solver_failure = 0, output_error = 0,
      crashed = 0;
};
[[nodiscard]] VerdictCounts count_verdicts(const SweepResult& result);
// "45 variants: 12 passed, 33 violated a limit" and so on.
[[nodiscard]] std::string describe(const VerdictCounts& counts);

// The checks of all variants, each (cable, limit) once, in the order they first appear.
struct CheckKey {
  std::string cable;
  std::string limit;
  std::string unit;
};
[[nodiscard]] std::vector<CheckKey> check_keys(const SweepResult& result);
// The variant's check for the key, or null.
[[nodiscard]] const CheckResult* find_check(const VariantResult& variant, const CheckKey& key);

}  // namespace wiresim::sweep
