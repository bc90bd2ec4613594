// `wiresim validate JOB.yaml`: checks a job file without running it. Exit 0 ok, 2 bad input.
#include <fmt/format.h>

#include "cli/commands.h"
#include "job/load_job.h"
#include "sim/attachment_clearance.h"
#include "sim/motion.h"

namespace wiresim {

int run_validate(const ValidateOptions& options) {
  try {
    const Job job = load_job(options.job_path, LoadOptions{options.allow_outside});
    int clamps = 0;
    for (const CableSpec& c : job.cables) clamps += static_cast<int>(c.attachments.size());
    fmt::print("{}: ok ({} cable(s), {} attachment(s), {} body(ies), {})\n", options.job_path,
               job.cables.size(), clamps, job.bodies.size(),
               job.robot ? fmt::format("{}-joint robot", job.robot->kinematics->num_joints())
                         : "no robot");
    for (const JobDiagnostic& warning : job.warnings) fmt::print("{}\n", format_warning(warning));
    // Geometry the schema cannot judge: clamps inside bodies over the motion (a warning).
    for (const EmbeddedAttachment& e : embedded_attachments(job, Motion(job).plan().times)) {
      fmt::print("warning: {}\n", describe(e));
    }
    return 0;
  } catch (const JobError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 2;
  }
}

}  // namespace wiresim
