// Where a clamp holds its cable inside a body. Contact is switched off next to attachments (a
// clamp on a link's surface must not fight it), so such an overlap is invisible to the solver:
// the body pushes the cable out just past the ignored zone instead, with a curvature that grows
// as the elements shrink. The job is then wrong, not the cable, and the user should hear of it.
#pragma once

#include <string>
#include <vector>

#include "job/job.h"

namespace wiresim {

struct EmbeddedAttachment {
  std::string cable;
  std::string attachment;
  std::string body;
  // Distance from the cable's surface to the body's surface at the attachment point, m; < 0:
  // the cable is held this deep inside the body. The worst over the checked times.
  double clearance_m = 0.0;
  double time_s = 0.0;  // when it is worst
};

// An overlap up to this fraction of the cable's radius is a clamp pressing the jacket (and within
// the smooth onset of the contact force); deeper is reported.
inline constexpr double kEmbeddedFractionOfRadius = 0.25;

// Checks every attachment of every cable against the bodies that cable touches, at the given
// motion times, and returns those whose cable surface lies deeper than
// kEmbeddedFractionOfRadius of the radius inside a body (worst body and time each), in job
// order.
[[nodiscard]] std::vector<EmbeddedAttachment> embedded_attachments(
    const Job& job, const std::vector<double>& times_s);

// One line for the user, e.g. "cable 'c': attachment 'pin' holds the cable 48.0 mm inside body
// 'housing' at t = 0.500 s; ...".
[[nodiscard]] std::string describe(const EmbeddedAttachment& embedded);

}  // namespace wiresim
