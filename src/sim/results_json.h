// results.json (schema "wiresim.results/1", docs/results-format.md) and steps.csv: the run's
// results as files, and back. The renderer and the report read these, never the solver.
#pragma once

#include <filesystem>
#include <string>

#include "job/job.h"
#include "sim/run.h"

namespace wiresim {

inline constexpr const char* kResultsSchema = "wiresim.results/1";

// The whole document, one step per line. Numbers are written in their shortest round-trip form
// (reading them back gives the same doubles).
[[nodiscard]] std::string results_json(const Job& job, const RunResult& result);

// Reads a results.json back. Throws std::runtime_error naming the file on a missing file, bad
// JSON or another schema.
[[nodiscard]] RunResult read_results(const std::filesystem::path& path);

// One row per step: index, time, phase, iterations, cutbacks, then per cable the worst values of
// the step (max stress, min bend radius, max axial strain, max contact line force, max clamp
// force).
[[nodiscard]] std::string steps_csv(const Job& job, const RunResult& result);

}  // namespace wiresim
