// Reading a YAML job file (docs/job-format.md) into a validated, SI-unit wiresim::Job.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "job/job.h"

namespace wiresim {

// "FILE:LINE:COLUMN: KEY.PATH: message"; the line/column part is left out when unknown (0) and
// the key path when empty (e.g. a YAML syntax error or an unreadable file).
[[nodiscard]] std::string format_diagnostic(const JobDiagnostic& diagnostic);
// The same for a warning: "FILE:LINE:COLUMN: KEY.PATH: warning: message".
[[nodiscard]] std::string format_warning(const JobDiagnostic& warning);

// Every problem of a rejected job. what() is all diagnostics, one per line, in file order.
class JobError : public std::runtime_error {
 public:
  explicit JobError(std::vector<JobDiagnostic> diagnostics);
  [[nodiscard]] const std::vector<JobDiagnostic>& diagnostics() const noexcept {
    return diagnostics_;
  }

 private:
  std::vector<JobDiagnostic> diagnostics_;
};

struct LoadOptions {
  // Files a job names (STL meshes, CSV waypoints) must lie inside the job file's folder tree,
  // compared as canonical paths (symlinks resolved), so a job from someone else cannot read
  // files elsewhere on the machine; `--allow-outside` lifts that.
  bool allow_outside = false;
};

// Reads, checks and converts the job file, and checks the motion it plans (every planned step's
// robot pose, attachment and body poses, the memory the run's results would take) before
// anything is solved: a job it returns runs without a bad-input failure. Relative file
// references in it (STL meshes, CSV waypoints) resolve against the job file's folder. The job
// file and the files it names are read only if they are regular files within size limits.
// Throws JobError listing every independent problem found; never returns a partially valid job.
// Doubts that do not stop the run are in Job::warnings.
[[nodiscard]] Job load_job(const std::filesystem::path& path, const LoadOptions& options = {});

// The same for YAML text already in memory; path_for_messages names the file in diagnostics
// and its folder anchors relative file references (it need not exist).
[[nodiscard]] Job parse_job(std::string_view yaml_text,
                            const std::filesystem::path& path_for_messages,
                            const LoadOptions& options = {});

}  // namespace wiresim
