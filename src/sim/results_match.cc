#include "sim/results_match.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "job/cable_mesh.h"
#include "sim/motion.h"

namespace wiresim {
namespace {

// Numbers the run wrote from the job are the same doubles when the job is unchanged (shortest
// round-trip form); the slack only forgives a job rewritten in other units.
bool same(double a, double b, double scale) {
  return std::abs(a - b) <= 1e-9 * scale;
}

class Matcher {
 public:
  Matcher(const ResultsFile& results, const Job& job) : results_(results), job_(job) {}

  [[noreturn]] void differ(const std::string& location, const std::string& what) const {
    throw ResultsError(results_.path, location,
                       fmt::format("{}: the job {} no longer matches these results (was it "
                                   "changed after the run? run it again)",
                                   what, job_.path.string()));
  }

  void cables() const {
    if (results_.cables.size() != job_.cables.size()) {
      differ("cables", fmt::format("{} cable(s) in the results, {} in the job",
                                   results_.cables.size(), job_.cables.size()));
    }
    for (size_t c = 0; c < job_.cables.size(); ++c) cable(c);
  }

  void cable(size_t c) const {
    const ResultsCable& r = results_.cables[c];
    const CableSpec& j = job_.cables[c];
    const std::string at = fmt::format("cables[{}]", c);
    if (r.name != j.name) {
      differ(at + ".name",
             fmt::format("cable '{}' in the results, '{}' in the job", r.name, j.name));
    }
    const std::string of = fmt::format("of cable '{}'", j.name);
    if (!same(r.radius_m, j.radius_m, j.radius_m)) {
      differ(at + ".radius", fmt::format("radius {} {} m in the results, {} m in the job", of,
                                         r.radius_m, j.radius_m));
    }
    if (!same(r.length_m, j.length_m, j.length_m)) {
      differ(at + ".length", fmt::format("length {} {} m in the results, {} m in the job", of,
                                         r.length_m, j.length_m));
    }
    if (r.elements != j.elements) {
      differ(at + ".elements", fmt::format("{} elements {} in the results, {} in the job",
                                           r.elements, of, j.elements));
    }
    if (r.attachments.size() != j.attachments.size()) {
      differ(at + ".attachments", fmt::format("{} attachment(s) {} in the results, {} in the job",
                                              r.attachments.size(), of, j.attachments.size()));
    }
    for (size_t a = 0; a < j.attachments.size(); ++a) {
      const ResultsAttachment& x = r.attachments[a];
      const AttachmentSpec& y = j.attachments[a];
      const std::string where = fmt::format("{}.attachments[{}]", at, a);
      if (x.name != y.name) {
        differ(where + ".name", fmt::format("attachment '{}' {} in the results, '{}' in the job",
                                            x.name, of, y.name));
      }
      if (!same(x.s_m, y.s_m, j.length_m)) {
        differ(where + ".s", fmt::format("attachment '{}' {} at s = {} m in the results, {} m in "
                                         "the job",
                                         y.name, of, x.s_m, y.s_m));
      }
      if (x.link != y.link) {
        differ(where + ".link", fmt::format("attachment '{}' {} on link {} in the results, {} in "
                                            "the job",
                                            y.name, of, x.link, y.link));
      }
      // The kind decides whether torque passes: a swivel for a clamp is another cable problem.
      if (x.kind != y.kind || x.clamp != y.tangent_L.has_value()) {
        differ(where + (x.clamp != y.tangent_L.has_value() ? ".clamp" : ".type"),
               fmt::format("attachment '{}' {} is a {} in the results, a {} in "
                           "the job",
                           y.name, of, attachment_kind_name(x.kind), attachment_kind_name(y.kind)));
      }
    }
    const std::vector<double> node_s = cable_node_s(j);
    for (size_t i = 0; i < node_s.size(); ++i) {
      if (!same(r.node_s_m[i], node_s[i], j.length_m)) {
        differ(fmt::format("{}.node_s[{}]", at, i),
               fmt::format("node {} {} at s = {} m in the results, {} m in the job's mesh", i, of,
                           r.node_s_m[i], node_s[i]));
      }
    }
  }

  // Every step's joint values are the job's trajectory at the step's time (the steps before the
  // motion hold the start pose, at the start time).
  void robot() const {
    if (results_.angles_in_degrees != job_.angles_in_degrees) {
      differ("job.angle_unit", fmt::format("joint values in {} in the results, {} in the job",
                                           results_.angles_in_degrees ? "deg" : "rad",
                                           job_.angles_in_degrees ? "deg" : "rad"));
    }
    const size_t joints =
        job_.robot ? static_cast<size_t>(job_.robot->kinematics->num_joints()) : 0;
    Motion motion(job_);
    for (size_t k = 0; k < results_.run.steps.size(); ++k) {
      const StepResult& step = results_.run.steps[k];
      if (step.joints.size() != joints) {
        differ(fmt::format("steps[{}].joints", k),
               fmt::format("{} joint value(s) in the results, {} joint(s) in the job",
                           step.joints.size(), joints));
      }
      if (joints == 0) continue;
      motion.evaluate(step.time_s);
      const std::vector<double> q = motion.joints_in_job_units();
      for (size_t i = 0; i < joints; ++i) {
        if (!same(step.joints[i], q[i], 1.0 + std::abs(q[i]))) {
          differ(fmt::format("steps[{}].joints[{}]", k, i),
                 fmt::format("joint {} at t = {} s is {} in the results, {} on the job's "
                             "trajectory",
                             i + 1, step.time_s, step.joints[i], q[i]));
        }
      }
    }
  }

  // The bodies a cable may touch, by name (contact.bodies, empty = all).
  bool touches(const CableSpec& cable, const std::string& body) const {
    if (!cable.contact.enabled) return false;
    const bool exists = std::any_of(job_.bodies.begin(), job_.bodies.end(),
                                    [&](const BodySpec& b) { return b.name == body; });
    const std::vector<std::string>& names = cable.contact.bodies;
    return exists && (names.empty() || std::find(names.begin(), names.end(), body) != names.end());
  }

  void contact() const {
    for (size_t k = 0; k < results_.run.steps.size(); ++k) {
      const StepResult& step = results_.run.steps[k];
      for (size_t c = 0; c < step.cables.size(); ++c) {
        const CableSpec& cable = job_.cables[c];
        const int gauss =
            cable.contact.gauss_points > 0 ? cable.contact.gauss_points : cable.gauss_points;
        const std::vector<ContactResult>& points = step.cables[c].contact;
        for (size_t i = 0; i < points.size(); ++i) {
          const std::string at = fmt::format("steps[{}].cables[{}].contact[{}]", k, c, i);
          if (!touches(cable, points[i].body)) {
            differ(at + ".body", fmt::format("cable '{}' touches body '{}' in the results, which "
                                             "the job has no contact with",
                                             cable.name, points[i].body));
          }
          if (points[i].gauss_point >= gauss) {
            differ(at + ".gauss_point",
                   fmt::format("Gauss point {} of cable '{}', which has {} per element in the "
                               "job",
                               points[i].gauss_point, cable.name, gauss));
          }
        }
      }
    }
    const std::vector<EmbeddedAttachment>& embedded = results_.run.embedded_attachments;
    for (size_t i = 0; i < embedded.size(); ++i) {
      const auto cable =
          std::find_if(job_.cables.begin(), job_.cables.end(),
                       [&](const CableSpec& c) { return c.name == embedded[i].cable; });
      if (cable == job_.cables.end() || !touches(*cable, embedded[i].body)) {
        differ(fmt::format("embedded_attachments[{}].body", i),
               fmt::format("cable '{}' is held inside body '{}' in the results, which the job "
                           "has no contact with",
                           embedded[i].cable, embedded[i].body));
      }
    }
  }

 private:
  const ResultsFile& results_;
  const Job& job_;
};

}  // namespace

void check_results_match_job(const ResultsFile& results, const Job& job) {
  const Matcher m(results, job);
  m.cables();
  m.robot();
  m.contact();
}

}  // namespace wiresim
