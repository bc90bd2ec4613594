// job.json (schema "wiresim.job/1", docs/results-format.md): the validated Job as the run used
// it, every key with its default filled in, written in the job file's own units, so that two runs
// can be compared input by input (`wiresim compare`) and a run documents exactly what it solved.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "job/job.h"

namespace wiresim {

inline constexpr const char* kJobSchema = "wiresim.job/1";

// The document: the keys and layout of a job file (docs/job-format.md), lengths in the file's
// length unit and angles in its angle unit as `units` says, everything else SI. Values the
// loader derived are written as it derived them: `diameter` as `radius`, `mass_per_length` as
// `weight_per_length`, CSV waypoints inline, mesh files as absolute paths, directions unit
// length, poses as position + rpy. Keys in the order of the job format. Deterministic.
[[nodiscard]] nlohmann::ordered_json job_document(const Job& job);

// job_document as text: two-space indented, vectors on one line, a final newline.
[[nodiscard]] std::string job_json(const Job& job);

// The unit of the number at key_path in a job document, with key paths as the loader's messages
// write them ("cables[0].attachments[1].position[0]"): the document's length or angle unit for
// lengths and angles (a joint's own values by its type), the SI unit of the rest ("N/m", "Pa",
// "s"), "" for pure numbers, directions, and values that are not numbers or not there.
[[nodiscard]] std::string job_value_unit(const nlohmann::ordered_json& document,
                                         const std::string& key_path);

}  // namespace wiresim
