#include "reports/twist_plots.h"

#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "reports/html_parts.h"

namespace wiresim::reports {
namespace {

// Index of a quantity in kQuantities (the baseline's curves are stored by it).
size_t quantity_index(StepQuantity member) {
  for (size_t q = 0; q < kQuantities.size(); ++q) {
    if (kQuantities[q].member == member) return q;
  }
  return 0;
}

// Radians to the job's angle unit, and that unit's name.
double angle(const Job& job, double rad) {
  return job.angles_in_degrees ? rad * 180.0 / std::numbers::pi : rad;
}
const char* angle_unit(const Job& job) {
  return job.angles_in_degrees ? "deg" : "rad";
}

std::optional<double> scaled(const std::optional<double>& x, double factor) {
  return x ? std::optional<double>(*x * factor) : std::nullopt;
}

}  // namespace

std::string twist_over_motion_html(const Job& job, size_t cable, const CableMetrics& metrics,
                                   const BaselineCable* old) {
  const CableSpec& spec = job.cables[cable];
  if (spec.model == CableModelKind::kTorsionFree) return "";
  const double per_rad = angle(job, 1.0);
  const auto curves = [&](StepQuantity member, double factor) {
    std::pair<Points, Points> out;
    for (const CableStepMetrics& s : metrics.steps) {
      out.first.emplace_back(s.time_s, factor * (s.*member).value);
    }
    if (old != nullptr) {
      const size_t q = quantity_index(member);
      for (const auto& [time, values] : old->steps)
        out.second.emplace_back(time, factor * values[q]);
    }
    return out;
  };
  std::string html;
  const std::string rate_unit = fmt::format("{}/m", angle_unit(job));
  const auto rate = curves(&CableStepMetrics::max_twist_rate_radpm, per_rad);
  html += svg_plot("max |twist rate|", rate_unit, rate.first,
                   scaled(spec.limits.max_twist_rate_radpm, per_rad), "time [s]", rate.second);
  const auto torque = curves(&CableStepMetrics::max_torque_Nm, 1.0);
  html += svg_plot("max |torque|", "N m", torque.first, spec.limits.max_torque_Nm, "time [s]",
                   torque.second);
  // Between the ends of a cable with one attachment there is nothing that winds it up.
  if (spec.attachments.size() < 2) return html;
  Points twist;
  for (const CableStepMetrics& s : metrics.steps) {
    twist.emplace_back(s.time_s, angle(job, s.end_to_end_twist_rad));
  }
  Points old_twist;
  if (old != nullptr) {
    for (const auto& [time, rad] : old->end_to_end_twist_rad) {
      old_twist.emplace_back(time, angle(job, rad));
    }
  }
  const std::string title =
      fmt::format("twist {} to {}", spec.attachments.front().name, spec.attachments.back().name);
  html += svg_plot(title, angle_unit(job), twist, std::nullopt, "time [s]", old_twist);
  return html;
}

std::string twist_along_cable_html(const Job& job, size_t cable, const CableMetrics& metrics,
                                   const RunResult& result, const BaselineCable* old) {
  const CableSpec& spec = job.cables[cable];
  if (spec.model == CableModelKind::kTorsionFree) return "";
  const CableStepMetrics* worst =
      worst_step(metrics, &CableStepMetrics::max_twist_rate_radpm, false);
  if (worst == nullptr) return "";
  const StepResult* step = nullptr;
  for (const StepResult& r : result.steps) {
    if (r.index == worst->step) step = &r;
  }
  if (step == nullptr || cable >= step->cables.size()) return "";
  Points twist;
  for (const SectionSample& s : step->cables[cable].sections) {
    twist.emplace_back(s.s_m, angle(job, s.twist_angle_rad));
  }
  Points old_twist;
  std::string old_step;
  if (old != nullptr && old->worst_twist_step >= 0) {
    for (const auto& [s_m, rad] : old->twist_angle_rad)
      old_twist.emplace_back(s_m, angle(job, rad));
    old_step = fmt::format("; the baseline's dashed at its step {}, t = {:.3f} s",
                           old->worst_twist_step, old->worst_twist_time_s);
  }
  return fmt::format(
             "<h2>Cable '{}' twist along its length at step {} (t = {:.3f} s, its largest twist "
             "rate {:.4g} {}/m at s = {:.3f} m{})</h2>\n",
             xml_escape(spec.name), worst->step, worst->time_s,
             angle(job, worst->max_twist_rate_radpm.value), angle_unit(job),
             worst->max_twist_rate_radpm.s_m, old_step) +
         svg_plot("twist angle", angle_unit(job), twist, std::nullopt, "arc length s [m]",
                  old_twist);
}

}  // namespace wiresim::reports
