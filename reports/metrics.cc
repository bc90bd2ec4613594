#include "reports/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "job/cable_mesh.h"

namespace wiresim::reports {
namespace {

// A NaN wins and stays: a value that cannot be judged must not hide behind its neighbours.
void take_max(WorstPoint& worst, double value, double s, const std::string& where = "") {
  if (std::isnan(worst.value)) return;
  if (value > worst.value || std::isnan(value)) worst = {value, s, where};
}

// Where arc length s lies, in the words of the job: the attachment within half an element, or
// the span between two attachments ("upper_arm - forearm"; "start" and "end" beyond them).
std::string place_on_cable(const CableSpec& spec, double s, const std::vector<double>& node_s) {
  const std::vector<AttachmentSpec>& a = spec.attachments;
  const auto element_at = [&](double x) {
    const auto above = std::upper_bound(node_s.begin(), node_s.end(), x);
    const int e = static_cast<int>(above - node_s.begin()) - 1;
    return std::clamp(e, 0, static_cast<int>(node_s.size()) - 2);
  };
  const int e = element_at(s);
  const double h = node_s[e + 1] - node_s[e];
  for (const AttachmentSpec& attachment : a) {
    if (std::abs(s - attachment.s_m) <= 0.5 * h) return attachment.name;
  }
  size_t next = 0;
  while (next < a.size() && a[next].s_m < s) ++next;
  const std::string before = next == 0 ? "start" : a[next - 1].name;
  const std::string after = next == a.size() ? "end" : a[next].name;
  return before + " - " + after;
}

CableStepMetrics step_metrics(const CableSpec& spec, const StepResult& step,
                              const CableStepResult& c) {
  CableStepMetrics m;
  m.step = step.index;
  m.time_s = step.time_s;
  m.min_bend_radius_m.value = std::numeric_limits<double>::infinity();
  for (const SectionSample& s : c.sections) {
    take_max(m.max_stress_Pa, s.stress_max_Pa, s.s_m);
    take_max(m.max_axial_stress_Pa, std::abs(s.stress_axial_Pa), s.s_m);
    take_max(m.max_bending_stress_Pa, s.stress_bending_Pa, s.s_m);
    take_max(m.max_strain, std::abs(s.axial_strain), s.s_m);
    if (!std::isnan(m.min_bend_radius_m.value) &&
        (s.bend_radius_m < m.min_bend_radius_m.value || std::isnan(s.bend_radius_m))) {
      m.min_bend_radius_m = {s.bend_radius_m, s.s_m, ""};
    }
  }
  std::map<std::string, double> per_body;
  for (const ContactResult& k : c.contact) {
    take_max(m.max_contact_force_N_m, k.line_force_N_m, k.s_m, k.body);
    per_body[k.body] += k.weight_m * k.line_force_N_m;
  }
  m.contact_force_per_body_N.assign(per_body.begin(), per_body.end());
  const std::vector<double> node_s = cable_node_s(spec);
  for (WorstPoint* section_worst :
       {&m.max_stress_Pa, &m.max_axial_stress_Pa, &m.max_bending_stress_Pa, &m.max_strain,
        &m.min_bend_radius_m}) {
    section_worst->where = place_on_cable(spec, section_worst->s_m, node_s);
  }
  const std::vector<int> nodes = attachment_nodes(spec, node_s);
  for (size_t a = 0; a < c.reactions.size() && a < spec.attachments.size(); ++a) {
    const double s = spec.attachments[a].s_m;
    take_max(m.max_clamp_force_N, c.reactions[a].force_N.norm(), s, c.reactions[a].attachment);
    take_max(m.max_clamp_moment_Nm, c.reactions[a].moment_Nm.norm(), s, c.reactions[a].attachment);
  }
  // Tautness of each span between consecutive attachments: 1 = pulled straight.
  for (size_t a = 0; a + 1 < nodes.size(); ++a) {
    const double length = node_s[nodes[a + 1]] - node_s[nodes[a]];
    if (length <= 0.0) continue;
    const double chord = (c.nodes_W[nodes[a + 1]] - c.nodes_W[nodes[a]]).norm();
    take_max(m.max_tautness, chord / length, 0.5 * (node_s[nodes[a]] + node_s[nodes[a + 1]]),
             spec.attachments[a].name + " - " + spec.attachments[a + 1].name);
  }
  m.iterations = c.iterations;
  m.cutbacks = c.cutbacks;
  m.unstable = c.negative_eigenvalues > 0;
  return m;
}

}  // namespace

std::vector<CableMetrics> compute_metrics(const Job& job, const RunResult& result) {
  std::vector<CableMetrics> out(job.cables.size());
  for (size_t c = 0; c < job.cables.size(); ++c) out[c].cable = job.cables[c].name;
  for (const StepResult& step : result.steps) {
    if (step.phase != Phase::kMotion) continue;
    for (size_t c = 0; c < job.cables.size() && c < step.cables.size(); ++c) {
      out[c].steps.push_back(step_metrics(job.cables[c], step, step.cables[c]));
    }
  }
  return out;
}

const CableStepMetrics* worst_step(const CableMetrics& cable, StepQuantity quantity, bool minimum) {
  const CableStepMetrics* worst = nullptr;
  for (const CableStepMetrics& step : cable.steps) {
    const double value = (step.*quantity).value;
    if (std::isnan(value)) continue;
    const double so_far = worst == nullptr ? 0.0 : ((*worst).*quantity).value;
    if (worst == nullptr || (minimum ? value < so_far : value > so_far)) worst = &step;
  }
  return worst;
}

const CableStepMetrics* first_nan(const CableMetrics& cable, StepQuantity quantity) {
  for (const CableStepMetrics& step : cable.steps) {
    if (std::isnan((step.*quantity).value)) return &step;
  }
  return nullptr;
}

}  // namespace wiresim::reports
