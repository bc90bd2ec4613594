// `wiresim sweep merge DIR RUN_DIRS…`: which variant of the plan in DIR (sweep/fanout.h) each
// run directory gathered from other machines is, and how its run ended. docs/sweeps.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/fanout.h"
#include "sweep/process_pool.h"

namespace wiresim::sweep {

struct MergedRun {
  std::size_t variant = 0;  // index into plan.variants
  std::filesystem::path dir;
  ProcessOutcome process;  // the exit code as recorded (variant.json) or read off report.json
};

// A run directory is identified by
//  1. its variant.json (run-variant.sh writes it): the plan id must be this plan's and the id
//     one of its variants; when the run wrote a job.json, its fingerprint must be the variant's;
//  2. else its job.json alone (a plain `wiresim run` of a variant file): the variant whose
//     validated job has that fingerprint (of several equal ones, the one named like the folder,
//     else the first not yet taken).
// A folder that is neither, matches no variant, or is a second run of one variant is a problem,
// appended with the folder's path and what it holds; the others are returned in plan order.
// `plan_dir` is the folder of the plan (its variants/ name a difference in the messages).
[[nodiscard]] std::vector<MergedRun> identify_runs(
    const SweepPlan& plan, const std::filesystem::path& plan_dir,
    const std::vector<std::filesystem::path>& run_dirs, std::vector<std::string>& problems);

// Copies a file tree (regular files and folders; symbolic links are left out), by hard links
// where the file system allows (a run's results.json is large), else by copying. Throws
// OutputError.
void copy_tree(const std::filesystem::path& from, const std::filesystem::path& to);

// The JSON value at an indexed key path (`cables[0].attachments[1].s`), or null.
[[nodiscard]] nlohmann::json json_at(const nlohmann::json& document, const std::string& key_path);

// The key paths (keys in sorted order) at which two documents differ, at most `limit` of them;
// empty when equal.
[[nodiscard]] std::vector<std::string> differences(const nlohmann::json& a, const nlohmann::json& b,
                                                   std::size_t limit);

}  // namespace wiresim::sweep
