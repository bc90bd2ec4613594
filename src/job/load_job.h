// Reading a YAML job file (docs/job-format.md) into a validated, SI-unit wiresim::Job.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "job/job.h"

namespace wiresim {

// One problem found in a job file: where (file, 1-based line and column of the offending value
// or key, key path) and what, as one readable sentence.
struct JobDiagnostic {
  SourceMark mark;
  std::string message;
};

// "FILE:LINE:COLUMN: KEY.PATH: message"; the line/column part is left out when unknown (0) and
// the key path when empty (e.g. a YAML syntax error or an unreadable file).
[[nodiscard]] std::string format_diagnostic(const JobDiagnostic& diagnostic);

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

// Reads, checks and converts the job file. Relative file references in it (STL meshes, CSV
// waypoints) resolve against the job file's folder. Throws JobError listing every independent
// problem found; never returns a partially valid job.
[[nodiscard]] Job load_job(const std::filesystem::path& path);

// The same for YAML text already in memory; path_for_messages names the file in diagnostics
// and its folder anchors relative file references (it need not exist).
[[nodiscard]] Job parse_job(std::string_view yaml_text,
                            const std::filesystem::path& path_for_messages);

}  // namespace wiresim
