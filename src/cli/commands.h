// The subcommands of the wiresim command line. Each returns the process exit code
// (cli/exit_codes.h): 0 success, 1 a limit or acceptance bound violated, 2 bad input, 3 solver
// failure, 4 the output cannot be written. `run` and `render` throw UnsafeOutput (exit 2) and
// OutputError (exit 4) from sim/output_error.h, which main() maps.
#pragma once

#include <string>
#include <vector>

namespace wiresim {

struct VerifyOptions {
  std::string case_name = "all";
  bool json = false;
  bool list = false;
};

int run_verify(const VerifyOptions& options);

struct RunOptions {
  std::string job_path;
  std::string output_dir;  // empty: out/<job file stem>/
  bool no_render = false;
  bool quiet = false;
  std::string baseline_dir;    // a previous run to compare with in report.html
  bool allow_outside = false;  // the job may name files outside its folder (job/load_job.h)
};

int run_run(const RunOptions& options);

struct RenderOptions {
  std::string results_dir;
  bool allow_outside = false;
};

int run_render(const RenderOptions& options);

struct ExportOptions {
  std::string results_dir;
  bool vtk = false;
  bool allow_outside = false;
};

int run_export(const ExportOptions& options);

struct CompareOptions {
  std::string old_dir;
  std::string new_dir;
  double tolerance = 1e-6;     // relative; finite and >= 0
  bool allow_missing = false;  // list cables of one run only instead of exit 2
};

int run_compare(const CompareOptions& options);

struct ValidateOptions {
  std::string job_path;
  bool allow_outside = false;
};

int run_validate(const ValidateOptions& options);

struct SweepOptions {
  std::string job_path;
  std::vector<std::string> vary;  // PATH=VALUES, one per --vary
  bool zip = false;               // pair the values instead of the grid
  std::string output_dir;         // empty: out/<job file stem>_sweep/
  int jobs = 0;                   // variants run at a time; 0: one per core
  bool no_render = false;
  bool quiet = false;
  bool allow_outside = false;
  std::string emit;  // "github", "gitlab", "slurm": write the jobs for elsewhere, run nothing
};

// `wiresim sweep` (cli/command_sweep.cc, docs/sweeps.md).
int run_sweep(const SweepOptions& options);

struct SweepMergeOptions {
  std::string dir;                    // written by `wiresim sweep --emit`
  std::vector<std::string> run_dirs;  // the runs gathered from the machines
  std::string output_dir;             // empty: dir itself
};

// `wiresim sweep merge DIR RUN_DIRS…`: the documents of a local sweep from runs made elsewhere.
int run_sweep_merge(const SweepMergeOptions& options);

struct OptimizeOptions {
  std::string job_path;
  std::vector<std::string> vary;  // PATH=MIN:MAX
  std::string objective;          // "worst_margin" or "length"
  std::string subject_to = "all_limits";
  std::string output_dir;  // empty: out/<job file stem>_optimize/
  int jobs = 0;            // runs at a time (the first points of a search)
  double tolerance = 0.0;  // 0: 1 mm for a length, else (MAX - MIN) / 1000
  int max_runs = 0;        // 0: the method's default
  bool no_render = false;
  bool quiet = false;
  bool allow_outside = false;
};

// `wiresim optimize` (cli/command_optimize.cc, docs/sweeps.md).
int run_optimize(const OptimizeOptions& options);

}  // namespace wiresim
