#include "job/plausibility.h"

#include <numbers>

#include <fmt/format.h>

namespace wiresim::job_detail {
namespace {

void warn_at(Context& ctx, const Value& value, std::string message) {
  ctx.diag.warning(value.mark(), value.path, std::move(message));
}

// "1e+07 Pa", with three significant digits.
std::string pascal(double x) {
  return fmt::format("{:.3g} Pa", x);
}

// GJ / EI far from cables, at the key that set GJ (none given: the default nu = 0.5 gives 2/3).
void check_torsion_ratio(Context& ctx, const MapReader& map, const CableSpec& cable) {
  using namespace plausible;
  if (cable.model != CableModelKind::kTorsion) return;
  // Without E (also the equivalent one of a given EA) or a radius the section has its own report,
  // and there is no EI to compare with.
  if (cable.radius_m <= 0.0 || cable.youngs_modulus_Pa <= 0.0) return;
  std::optional<Value> value;
  for (std::string_view key : {"torsional_stiffness", "shear_modulus", "poisson_ratio"}) {
    if (!value) value = map.get(key);
  }
  if (!value) return;
  const double EI = cable_section(cable).bending_stiffness_Nm2;
  const double GJ = cable_torsional_stiffness(cable);
  const double ratio = GJ / EI;
  if (ratio >= kMinTorsionRatio && ratio <= kMaxTorsionRatio) return;
  warn_at(ctx, *value,
          fmt::format("this gives GJ / EI = {:.3g} / {:.3g} = {:.3g}, far from cables and hoses "
                      "({:g} ... {:g}: a solid elastomer rod has 2/3, stranded cables less); "
                      "stiffnesses are SI (N m^2, Pa) whatever 'units' says",
                      GJ, EI, ratio, kMinTorsionRatio, kMaxTorsionRatio));
}

}  // namespace

void warn_implausible_section(Context& ctx, const MapReader& map, const CableSpec& cable) {
  using namespace plausible;
  const double r = cable.radius_m;
  const double d = 2.0 * r;
  const auto size_value = map.has("radius") ? map.get("radius") : map.get("diameter");
  if (size_value && (d < kMinDiameter_m || d > kMaxDiameter_m)) {
    warn_at(ctx, *size_value,
            fmt::format("a cable diameter of {} is far {} the {} ... {} of robot cables and "
                        "hoses: is the length unit right (units.length is '{}')?",
                        ctx.units.format_length(d), d < kMinDiameter_m ? "below" : "above",
                        ctx.units.format_length(kMinDiameter_m),
                        ctx.units.format_length(kMaxDiameter_m), ctx.units.length_name));
  }
  const double area = std::numbers::pi * r * r;
  const double second_moment = area * r * r / 4.0;
  const auto check_modulus = [&](std::string_view key, double modulus, std::string_view what) {
    const auto value = map.get(key);
    if (!value || (modulus >= kMinModulus_Pa && modulus <= kMaxModulus_Pa)) return;
    warn_at(ctx, *value,
            fmt::format("{} is {}, far from cable materials ({} for soft elastomers ... {} for "
                        "steel and beyond); stiffnesses are SI (Pa, N, N m^2) whatever 'units' "
                        "says",
                        what, pascal(modulus), pascal(kMinModulus_Pa), pascal(kMaxModulus_Pa)));
  };
  check_modulus("youngs_modulus", cable.youngs_modulus_Pa, "E");
  if (cable.axial_stiffness_N) {
    check_modulus("axial_stiffness", *cable.axial_stiffness_N / area,
                  "the modulus this EA amounts to on the cable's section, EA / (pi r^2),");
  }
  if (cable.bending_stiffness_Nm2) {
    check_modulus("bending_stiffness", *cable.bending_stiffness_Nm2 / second_moment,
                  "the modulus this EI amounts to on the cable's section, EI / (pi r^4 / 4),");
  }
  const auto weight_value =
      map.has("weight_per_length") ? map.get("weight_per_length") : map.get("mass_per_length");
  if (weight_value && cable.weight_per_length_N_m > 0.0) {
    const double density = cable.weight_per_length_N_m / (bounds::kStandardGravity * area);
    if (density < kMinDensity_kg_m3 || density > kMaxDensity_kg_m3) {
      warn_at(ctx, *weight_value,
              fmt::format("{:.3g} N/m on a cable of diameter {} means a density of {:.3g} kg/m^3, "
                          "orders of magnitude from any cable ({:g} ... {:g} kg/m^3): is it a "
                          "weight in N/m (mass_per_length takes kg/m), and is the diameter "
                          "right?",
                          cable.weight_per_length_N_m, ctx.units.format_length(d), density,
                          kMinDensity_kg_m3, kMaxDensity_kg_m3));
    }
  }
  check_torsion_ratio(ctx, map, cable);
}

}  // namespace wiresim::job_detail
