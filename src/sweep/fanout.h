// `wiresim sweep --emit github|gitlab|slurm`: a sweep whose variants run elsewhere. The plan
// (plan.json: the varied keys, every variant and the fingerprint of its validated job), the
// script that runs one variant (run-variant.sh) and the file a CI system or Slurm reads to start
// one job per variant. `wiresim sweep merge` reads the plan back (sweep/merge.h). docs/sweeps.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/vary.h"

namespace wiresim::sweep {

inline constexpr const char* kPlanSchema = "wiresim.sweep-plan/1";
inline constexpr const char* kRunRecordSchema = "wiresim.sweep-run/1";
// The most jobs one GitHub Actions matrix may generate, and one GitLab parallel:matrix.
inline constexpr std::size_t kGithubMatrixMax = 256;
inline constexpr std::size_t kGitlabMatrixMax = 200;

struct PlanVariant {
  std::string id;
  std::vector<std::string> values;  // one per Vary
  bool valid = true;                // false: its job was rejected (diagnostics), it is not run
  std::string diagnostics;
  std::string fingerprint;  // job_fingerprint of its validated job; empty when invalid
};

struct SweepPlan {
  std::string id;  // fingerprint of the plan itself: runs of another sweep are told apart
  std::string job_name;
  std::string job_file;  // as given to `wiresim sweep`
  bool zip = false;
  bool no_render = false;
  std::vector<Vary> varies;
  std::vector<PlanVariant> variants;
};

// A plan.json that cannot be read: exit 2.
class PlanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A job.json document with what differs between machines taken out: file names (`file`,
// `urdf`) keep only their last component.
[[nodiscard]] nlohmann::json normalised_job_document(nlohmann::json document);
// "fnv1a64:<16 hex digits>" of the normalised document's compact text: equal for the same job
// on any machine, different for any other value.
[[nodiscard]] std::string job_fingerprint(const nlohmann::json& document);

// Sets plan.id from everything else in the plan.
void seal_plan(SweepPlan& plan);
[[nodiscard]] nlohmann::json plan_json(const SweepPlan& plan);
// Throws PlanError naming the file and what is wrong.
[[nodiscard]] SweepPlan read_plan(const std::filesystem::path& plan_file);

// The ids of the variants that run (the valid ones), in order.
[[nodiscard]] std::vector<std::string> runnable_ids(const SweepPlan& plan);
// "cables[0].length=1.1 limits.max_clamp_force=7"
[[nodiscard]] std::string values_label(const SweepPlan& plan, const PlanVariant& variant);

// run-variant.sh: `sh DIR/run-variant.sh ID` runs variants/ID.yaml with `wiresim run` (the
// executable $WIRESIM, default `wiresim` in PATH) into DIR/runs/ID/, with its log.txt and the
// record variant.json ({schema, sweep: plan id, variant, exit_code, seconds}); exits with the
// run's exit code. POSIX sh: CI artifacts do not keep the executable bit.
[[nodiscard]] std::string run_variant_script(const SweepPlan& plan);

// One line of JSON for `strategy.matrix` (`fromJSON`): {"include": [{"variant": ID, "values":
// label}, …]}, the runnable variants. Throws PlanError beyond kGithubMatrixMax.
[[nodiscard]] std::string github_matrix(const SweepPlan& plan);

// A GitLab CI file for a child pipeline (`trigger: include: artifact:`): the job
// `wiresim-variant` with `parallel: matrix: [{VARIANT: [ids]}]` running run-variant.sh and
// keeping DIR/runs/$VARIANT/ as its artifact, and `wiresim-merge` building the index. `dir` is
// DIR as the CI jobs name it (relative to the project). Throws PlanError beyond kGitlabMatrixMax.
[[nodiscard]] std::string gitlab_include(const SweepPlan& plan, const std::string& dir);

// A Slurm batch script: `#SBATCH --array=0-(N-1)`, one task per runnable variant, the task
// selecting its variant by $SLURM_ARRAY_TASK_ID (one `K) variant=ID ;;` line each) and running
// run-variant.sh; `abs_dir` is DIR's absolute path (a cluster shares its file system), `exe`
// the wiresim executable used unless $WIRESIM is set.
[[nodiscard]] std::string slurm_script(const SweepPlan& plan, const std::filesystem::path& abs_dir,
                                       const std::filesystem::path& exe);

// A word for a shell command line: single-quoted unless it is made of safe characters only.
[[nodiscard]] std::string shell_quote(const std::string& word);

}  // namespace wiresim::sweep
