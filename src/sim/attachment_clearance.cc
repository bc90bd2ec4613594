#include "sim/attachment_clearance.h"

#include <fmt/format.h>

#include "sim/bodies.h"
#include "sim/motion.h"

namespace wiresim {

std::vector<EmbeddedAttachment> embedded_attachments(const Job& job,
                                                     const std::vector<double>& times_s) {
  Motion motion(job);
  Bodies bodies(job);
  std::vector<std::vector<EmbeddedAttachment>> worst(job.cables.size());
  std::vector<std::vector<const ContactBody*>> touched(job.cables.size());
  std::vector<std::vector<int>> indices(job.cables.size());
  for (size_t c = 0; c < job.cables.size(); ++c) {
    touched[c] = bodies.for_cable(job.cables[c], indices[c]);
    for (const AttachmentSpec& a : job.cables[c].attachments) {
      worst[c].push_back({job.cables[c].name, a.name, "", 0.0, 0.0});
    }
  }
  for (const double t : times_s) {
    motion.evaluate(t);
    bodies.place(motion);
    for (size_t c = 0; c < job.cables.size(); ++c) {
      const CableSpec& cable = job.cables[c];
      for (size_t i = 0; i < cable.attachments.size(); ++i) {
        const Eigen::Vector3d p_W = motion.target(cable.attachments[i]).p_W;
        for (size_t b = 0; b < touched[c].size(); ++b) {
          const double clearance = touched[c][b]->project(p_W).signed_distance - cable.radius_m;
          EmbeddedAttachment& w = worst[c][i];
          if (clearance < w.clearance_m) {
            w.clearance_m = clearance;
            w.body = bodies.body(indices[c][b]).name();
            w.time_s = t;
          }
        }
      }
    }
  }
  std::vector<EmbeddedAttachment> out;
  for (size_t c = 0; c < job.cables.size(); ++c) {
    for (const EmbeddedAttachment& w : worst[c]) {
      if (w.clearance_m < -kEmbeddedFractionOfRadius * job.cables[c].radius_m) out.push_back(w);
    }
  }
  return out;
}

std::string describe(const EmbeddedAttachment& e) {
  return fmt::format(
      "cable '{}': attachment '{}' holds the cable {:.1f} mm inside body '{}' at t = {:.3f} s; "
      "contact is off next to attachments, so the body pushes the cable out just past the clamp "
      "and the curvature there depends on the mesh: move the attachment or the body",
      e.cable, e.attachment, -1e3 * e.clearance_m, e.body, e.time_s);
}

}  // namespace wiresim
