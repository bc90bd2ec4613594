// libFuzzer target: the bytes as a job file, checked the way `wiresim validate` checks one.
// parse_job must either accept the job or throw JobError with at least one diagnostic (validate's
// exit 2). An accepted job then gets the rest of validate: the planned motion, Motion(job).plan(),
// and the attachment clearance over it; nothing may throw there, since validate catches only
// JobError and would end with no FILE:LINE message and the wrong exit code.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "job/load_job.h"
#include "sim/attachment_clearance.h"
#include "sim/motion.h"

namespace {

// Relative file references in the job (meshes, waypoint CSVs) resolve against this file's folder,
// which holds the few files the seed jobs name. The file itself need not exist.
const std::filesystem::path kJobPath =
    std::filesystem::path(WIRESIM_SOURCE_DIR) / "tests/fuzz/data/job/fuzz.yaml";

// validate checks every planned time; the target checks at most this many, evenly spread and
// including both ends, so that one input costs milliseconds however long its motion is (the
// work per time is the same, only repeated).
constexpr std::size_t kMaxCheckedTimes = 64;

std::vector<double> spread(const std::vector<double>& times) {
  if (times.size() <= kMaxCheckedTimes) return times;
  std::vector<double> out;
  out.reserve(kMaxCheckedTimes);
  for (std::size_t k = 0; k < kMaxCheckedTimes; ++k) {
    out.push_back(times[k * (times.size() - 1) / (kMaxCheckedTimes - 1)]);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wiresim;
  std::optional<Job> job;
  try {
    job.emplace(parse_job(fuzz::as_text(data, size), kJobPath));
  } catch (const JobError& e) {
    if (e.diagnostics().empty()) fuzz::finding("JobError without a diagnostic");
    for (const JobDiagnostic& d : e.diagnostics()) {
      if (d.message.empty()) {
        fuzz::finding("JobError with an empty message: " + std::string(e.what()));
      }
    }
    return 0;
  } catch (const std::exception& e) {
    fuzz::finding(std::string("parse_job threw something other than JobError: ") + e.what());
  }
  try {
    const StepPlan plan = Motion(*job).plan();
    for (const EmbeddedAttachment& e : embedded_attachments(*job, spread(plan.times))) {
      (void)describe(e);
    }
  } catch (const std::exception& e) {
    fuzz::finding(std::string("an accepted job fails validate's motion check: ") + e.what());
  }
  return 0;
}
