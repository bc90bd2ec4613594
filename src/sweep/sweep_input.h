// What every command that varies a job reads first (`wiresim sweep`, `sweep --emit`,
// `wiresim optimize`): the job with every check `run` makes, its YAML tree and files, and the
// --vary arguments checked against that tree. Problems are collected, not thrown, so that the
// command reports every one at once (exit 2, nothing run).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "job/job.h"
#include "sweep/variant_job.h"
#include "sweep/vary.h"

namespace wiresim::sweep {

struct SweepInput {
  Job job;
  BaseJob base;
  std::vector<Vary> varies;
  bool file_key_varied =
      false;  // a --vary sets a file name (each variant is checked before it runs)
};

// Loads job_path (allow_outside as for `run`) and checks each argument with check_vary. Appends
// one message per problem, in the job's diagnostic form where there is a place in the file, and
// returns nullopt when there is any (also when `problems` already held one on entry: the
// arguments are checked all the same, so that every problem is reported at once).
[[nodiscard]] std::optional<SweepInput> load_sweep_input(const std::string& job_path,
                                                         const std::vector<VaryArgument>& arguments,
                                                         bool allow_outside,
                                                         std::vector<std::string>& problems);

// A variant's job checked as `run` would check it, with the job's folder anchoring its file
// names: the validated job, or the diagnostics naming `variant_file` instead of the job.
struct VariantCheck {
  std::optional<Job> job;
  std::string diagnostics;  // one per line; empty when valid
};
[[nodiscard]] VariantCheck check_variant(const SweepInput& input, const std::string& yaml_text,
                                         const std::string& variant_file, bool allow_outside);

}  // namespace wiresim::sweep
