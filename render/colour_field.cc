#include "render/colour_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wiresim::render {
namespace {

// The twist field is a utilisation only when every cable has a limit: one colour bar cannot
// mix a ratio with a rate.
bool twist_relative_to_limit(const Job& job) {
  return !job.cables.empty() &&
         std::all_of(job.cables.begin(), job.cables.end(),
                     [](const CableSpec& c) { return c.limits.max_twist_rate_radpm.has_value(); });
}

}  // namespace

FieldScale field_scale(const Job& job, const CableSpec& cable) {
  FieldScale scale;
  scale.min_bend_radius_m = cable.limits.min_bend_radius_m.value_or(20.0 * cable.radius_m);
  if (twist_relative_to_limit(job)) scale.max_twist_rate_radpm = cable.limits.max_twist_rate_radpm;
  scale.per_rad = job.angles_in_degrees ? 180.0 / std::numbers::pi : 1.0;
  return scale;
}

double field_value(ColourField field, const SectionSample& s, const FieldScale& scale) {
  switch (field) {
    case ColourField::kStress:
      return s.stress_max_Pa * 1e-6;
    case ColourField::kBendUtilisation:
      return std::isfinite(s.bend_radius_m) && s.bend_radius_m > 0.0
                 ? scale.min_bend_radius_m / s.bend_radius_m
                 : 0.0;
    case ColourField::kAxialStrain:
      return s.axial_strain * 100.0;
    case ColourField::kContactForce:
      return 0.0;  // filled from the contact samples
    case ColourField::kTwist:
      return scale.max_twist_rate_radpm ? std::abs(s.twist_rate_radpm) / *scale.max_twist_rate_radpm
                                        : std::abs(s.twist_rate_radpm) * scale.per_rad;
  }
  return 0.0;
}

std::string field_label(const Job& job) {
  switch (job.render.field) {
    case ColourField::kStress:
      return "combined stress [MPa]";
    case ColourField::kBendUtilisation:
      return "bend utilisation rho_min/rho [-]";
    case ColourField::kAxialStrain:
      return "axial strain [%]";
    case ColourField::kContactForce:
      return "contact line force [N/m]";
    case ColourField::kTwist:
      if (twist_relative_to_limit(job)) return "twist utilisation |kappa_3|/max [-]";
      return job.angles_in_degrees ? "twist rate |kappa_3| [deg/m]"
                                   : "twist rate |kappa_3| [rad/m]";
  }
  return "";
}

std::optional<double> field_limit(const Job& job, const CableSpec& cable) {
  const LimitsSpec& l = cable.limits;
  switch (job.render.field) {
    case ColourField::kStress:
      if (l.max_stress_Pa) return *l.max_stress_Pa * 1e-6;
      return std::nullopt;
    case ColourField::kBendUtilisation:
      if (l.min_bend_radius_m) return 1.0;
      return std::nullopt;
    case ColourField::kAxialStrain:
      if (l.max_strain) return *l.max_strain * 100.0;
      return std::nullopt;
    case ColourField::kContactForce:
      return l.max_contact_force_N_m;
    case ColourField::kTwist: {
      if (!l.max_twist_rate_radpm) return std::nullopt;
      const FieldScale scale = field_scale(job, cable);
      return scale.max_twist_rate_radpm ? 1.0 : *l.max_twist_rate_radpm * scale.per_rad;
    }
  }
  return std::nullopt;
}

bool colours_by_utilisation(const Job& job) {
  return !job.cables.empty() &&
         std::all_of(job.cables.begin(), job.cables.end(),
                     [&](const CableSpec& c) { return field_limit(job, c).has_value(); });
}

std::string utilisation_label(const Job& job) {
  switch (job.render.field) {
    case ColourField::kStress:
      return "stress / max_stress [-]";
    case ColourField::kBendUtilisation:
      return "bend utilisation rho_min/rho [-]";
    case ColourField::kAxialStrain:
      return "|axial strain| / max_strain [-]";
    case ColourField::kContactForce:
      return "contact line force / max_contact_force [-]";
    case ColourField::kTwist:
      return "twist utilisation |kappa_3|/max [-]";
  }
  return "";
}

double field_range_max(const Job& job, double largest) {
  if (job.render.field == ColourField::kTwist && twist_relative_to_limit(job)) {
    return std::max(largest, 1.0);
  }
  return largest > 0.0 ? largest : 1.0;
}

}  // namespace wiresim::render
