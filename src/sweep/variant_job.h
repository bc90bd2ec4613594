// The job file of one sweep variant: the job's YAML tree with the varied values set and every
// file the job names made absolute, emitted as a complete job (docs/sweeps.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "job/job.h"
#include "sweep/process_pool.h"
#include "sweep/vary.h"

namespace wiresim::sweep {

// The job a sweep varies: its file, its YAML tree and the files it names (Job::files).
struct BaseJob {
  std::filesystem::path path;    // as given on the command line
  std::filesystem::path folder;  // the job file's folder, absolute: file names resolve here
  YAML::Node tree;
  std::vector<JobFileReference> files;
};

// Whether the key (an indexed path) is one at which the job names a file.
[[nodiscard]] bool is_file_key(const BaseJob& base, const std::string& indexed_path);

// The YAML text of the variant: a copy of the tree with each Vary's key set to the variant's
// value, and each file name the job writes replaced by the absolute path it resolved to (a
// varied file name: its absolute path from the job's folder), so the variant runs from any
// folder. Begins with comment lines naming the variant, the job and the values. Throws
// KeyPathError should a key no longer resolve (it cannot: the tree is the one checked).
// With `relative_to` (an absolute folder: where the variant file will lie), the file names are
// written relative to it instead, so that the variant runs wherever that folder and the job's
// folder lie the same way to each other (a CI checkout at another path: `sweep --emit`).
[[nodiscard]] std::string variant_yaml(const BaseJob& base, const std::vector<Vary>& varies,
                                       const Variant& variant,
                                       const std::filesystem::path& relative_to = {});

// The process that runs a variant written to `folder`/variants/<id>.yaml:
// `exe run variants/<id>.yaml -o runs/<id> -q [--no-render] [--allow-outside]` in `folder`,
// its standard output and error in runs/.<id>.log (beside the run's folder, which the run
// creates and replaces as a whole).
[[nodiscard]] ProcessTask variant_task(const std::filesystem::path& exe,
                                       const std::filesystem::path& folder, const std::string& id,
                                       bool no_render, bool allow_outside);

// After the task ended: its log moved to runs/<id>/log.txt, the folder created when the run
// wrote none (an invalid job). Throws OutputError.
void keep_variant_log(const ProcessTask& task, const std::filesystem::path& run_dir);

}  // namespace wiresim::sweep
