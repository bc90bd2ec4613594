// What the cable's colour shows (render.field): the value of a section sample, the label of the
// colour bar and the top of its range. Plain functions of the job and the results, so they can be
// checked without drawing.
#pragma once

#include <optional>
#include <string>

#include "job/job.h"
#include "sim/step_result.h"

namespace wiresim::render {

// What one cable's values are relative to.
struct FieldScale {
  double min_bend_radius_m = 0.0;  // the cable's limit, else 10 d
  // The cable's max_twist_rate when every cable has one (then the twist field is a utilisation,
  // one scale for all cables); unset: the twist field is the rate itself.
  std::optional<double> max_twist_rate_radpm;
  double per_rad = 1.0;  // radians to the job's angle unit (twist rate without a limit)
};

[[nodiscard]] FieldScale field_scale(const Job& job, const CableSpec& cable);

// The field at a section sample: stress in MPa, bend utilisation rho_min / rho, axial strain in
// %, twist as |kappa_3| / max_twist_rate or |kappa_3| in the job's angle unit per metre. Contact
// force is not a section quantity (0 here; frames.cc fills it from the contact points).
[[nodiscard]] double field_value(ColourField field, const SectionSample& s,
                                 const FieldScale& scale);

// The cable's limit of the field in field_value's units, if the cable has one: max_stress in MPa,
// 1 for the bend utilisation (with a min_bend_radius; without one its 20 r scale is no limit),
// max_strain in %, max_contact_force in N/m, max_twist_rate as field_value scales the twist.
[[nodiscard]] std::optional<double> field_limit(const Job& job, const CableSpec& cable);

// True when every cable has a limit of the field: then the frames colour by utilisation, the
// field over its cable's limit, one scale for all cables with the limit at 1.
[[nodiscard]] bool colours_by_utilisation(const Job& job);

// The colour bar's label of the utilisation of the field, e.g. "stress / max_stress [-]".
[[nodiscard]] std::string utilisation_label(const Job& job);

// The colour bar's label, with the unit.
[[nodiscard]] std::string field_label(const Job& job);

// The top of the colour range from the run's largest value: the largest, except that a
// utilisation relative to a twist limit spans at least 0 to 1 (the limit is the top colour
// until it is exceeded). 1 when nothing is above 0.
[[nodiscard]] double field_range_max(const Job& job, double largest);

}  // namespace wiresim::render
