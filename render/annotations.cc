#include "render/annotations.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "render/colour_field.h"
#include "render/framing.h"
#include "reports/metrics.h"
#include "sim/step_metrics.h"

namespace wiresim::render {
namespace {

// A quantity of the field as the callout shows it: the metric's worst point, its value in a
// unit people read and the limit in the same unit.
struct Shown {
  const WorstPoint* worst = nullptr;
  std::string name;
  double value = 0.0;
  std::optional<double> limit;
  std::string unit;
  bool minimum = false;  // smaller is worse
};

Shown shown(const Job& job, const CableSpec& spec, const CableStepMetrics& m) {
  const LimitsSpec& l = spec.limits;
  Shown out;
  const auto scaled = [](const std::optional<double>& x, double k) -> std::optional<double> {
    if (x) return *x * k;
    return std::nullopt;
  };
  switch (job.render.field) {
    case ColourField::kStress:
      out = {&m.max_stress_Pa, "stress", m.max_stress_Pa.value * 1e-6,
             scaled(l.max_stress_Pa, 1e-6), "MPa"};
      break;
    case ColourField::kBendUtilisation:
      out = {&m.min_bend_radius_m, "bend radius", m.min_bend_radius_m.value,
             l.min_bend_radius_m,  "m",           true};
      break;
    case ColourField::kAxialStrain:
      out = {&m.max_strain, "|axial strain|", m.max_strain.value * 100.0,
             scaled(l.max_strain, 100.0), "%"};
      break;
    case ColourField::kContactForce:
      out = {&m.max_contact_force_N_m, "contact line force", m.max_contact_force_N_m.value,
             l.max_contact_force_N_m, "N/m"};
      break;
    case ColourField::kTwist: {
      const double k = job.angles_in_degrees ? 180.0 / std::numbers::pi : 1.0;
      out = {&m.max_twist_rate_radpm, "twist rate", m.max_twist_rate_radpm.value * k,
             scaled(l.max_twist_rate_radpm, k), job.angles_in_degrees ? "deg/m" : "rad/m"};
      break;
    }
  }
  return out;
}

double utilisation_of(const Shown& q) {
  if (!q.limit || !(std::abs(*q.limit) > 0.0)) return 0.0;
  if (q.minimum) return std::isfinite(q.value) && q.value > 0.0 ? *q.limit / q.value : 0.0;
  return std::abs(q.value) / *q.limit;
}

std::string place(double s_m, const std::string& where) {
  return where.empty() ? fmt::format("s = {:.3f} m", s_m)
                       : fmt::format("s = {:.3f} m, {}", s_m, where);
}

std::string with_unit(double value, const std::string& unit) {
  return unit.empty() ? fmt::format("{:.4g}", value) : fmt::format("{:.4g} {}", value, unit);
}

}  // namespace

std::vector<reports::LimitCheck> result_checks(const ResultsFile& results, const Job& job) {
  return reports::check_limits(job, reports::compute_metrics(job, results.run), results.run);
}

FieldWorst field_worst(const Job& job, const std::vector<std::vector<double>>& node_s,
                       const StepResult& step) {
  FieldWorst best;
  const bool relative = colours_by_utilisation(job);
  double best_key = -1.0;
  for (size_t c = 0; c < step.cables.size() && c < job.cables.size(); ++c) {
    const CableSpec& spec = job.cables[c];
    const CableStepMetrics m = cable_step_metrics(spec, step, step.cables[c], node_s[c]);
    const Shown q = shown(job, spec, m);
    if (q.minimum && !std::isfinite(q.value)) continue;  // straight: no bend radius to show
    const double u = utilisation_of(q);
    const double key = relative ? u : (q.minimum ? 1.0 / q.value : std::abs(q.value));
    if (!(key > best_key)) continue;
    best_key = key;
    best.cable = static_cast<int>(c);
    best.s_m = q.worst->s_m;
    best.p_W = cable_point(node_s[c], step.cables[c], q.worst->s_m);
    best.utilisation = u;
    std::string first = fmt::format("worst now: {} {}", q.name, with_unit(q.value, q.unit));
    if (q.limit) {
      first += fmt::format(", limit {} ({:.0f} %)", with_unit(*q.limit, q.unit), 100.0 * u);
    }
    best.lines = {first, place(q.worst->s_m, q.worst->where)};
    if (job.cables.size() > 1) best.lines.back() += ", cable " + spec.name;
  }
  return best;
}

std::vector<Callout> step_callouts(const Job& job, const std::vector<reports::LimitCheck>& checks,
                                   const std::vector<std::vector<double>>& node_s,
                                   const StepResult& step) {
  std::vector<Callout> out;
  for (const reports::LimitCheck& check : checks) {
    if (check.status != reports::CheckStatus::kFailed) continue;
    for (size_t c = 0; c < job.cables.size() && c < step.cables.size(); ++c) {
      if (job.cables[c].name != check.cable) continue;
      const std::string unit = check.display_unit.empty() ? check.unit : check.display_unit;
      Callout callout;
      callout.p_W = cable_point(node_s[c], step.cables[c], check.s_m);
      callout.violated = true;
      callout.lines = {fmt::format("FAIL {}: {} {} {}", check.limit,
                                   with_unit(check.worst_value * check.display_scale, unit),
                                   check.is_minimum() ? "<" : ">",
                                   with_unit(check.limit_value * check.display_scale, unit)),
                       fmt::format("at step {}, {}", check.step, place(check.s_m, check.where))};
      out.push_back(std::move(callout));
    }
  }
  const FieldWorst worst = field_worst(job, node_s, step);
  if (worst.cable >= 0) out.push_back({worst.p_W, worst.lines, false});
  return out;
}

}  // namespace wiresim::render
