// A cable's rod model and torsional stiffness GJ: `model`, and at most one of
// `torsional_stiffness`, `shear_modulus` and `poisson_ratio` (docs/job-format.md, `cables`).
#include <algorithm>
#include <numbers>
#include <tuple>

#include <fmt/format.h>

#include "job/sections.h"

namespace wiresim::job_detail {
namespace {

// The keys that set GJ, each an alternative to the others.
constexpr std::string_view kTorsionKeys[] = {"torsional_stiffness", "shear_modulus",
                                             "poisson_ratio"};

// The torsion keys given, in the order they are written (so the report is at the second one the
// user wrote, whatever the order of kTorsionKeys).
std::vector<std::pair<std::string_view, Value>> given_torsion_keys(const MapReader& map) {
  std::vector<std::pair<std::string_view, Value>> given;
  for (std::string_view key : kTorsionKeys) {
    if (const auto v = map.get(key)) given.emplace_back(key, *v);
  }
  std::sort(given.begin(), given.end(), [](const auto& a, const auto& b) {
    return std::tie(a.second.key_mark.line, a.second.key_mark.column) <
           std::tie(b.second.key_mark.line, b.second.key_mark.column);
  });
  return given;
}

// Poisson's ratio of an isotropic material lies in (-1, 0.5]: G = E / (2 (1 + nu)) is infinite
// at -1, and 0.5 is the incompressible limit (rubber, the elastomer jacket of a cable).
std::optional<double> read_poisson_ratio(Diagnostics& diag, const Value& v) {
  const auto nu = read_number(diag, v);
  if (!nu) return std::nullopt;
  if (*nu > -1.0 && *nu <= 0.5) return nu;
  report(diag, v,
         fmt::format("Poisson's ratio must lie in (-1, 0.5], got {}: 0.5 is an incompressible "
                     "material (the elastomer jacket of a cable), and at -1 the shear modulus "
                     "E / (2 (1 + nu)) would be infinite",
                     as_written(v)));
  return std::nullopt;
}

// GJ as the rod will use it, within the bounds a given GJ has: a derived one can leave them
// (G = 1 Pa on a 1 µm radius gives GJ = 1.6e-24 N m^2). Reported at the key that made it.
void check_derived_torsional_stiffness(Context& ctx, const MapReader& map, const CableSpec& cable) {
  // Without E (also the equivalent one of a given EA) or a radius the section has its own report.
  if (cable.torsional_stiffness_Nm2 || cable.radius_m <= 0.0 || cable.youngs_modulus_Pa <= 0.0) {
    return;
  }
  const double EI = cable_section(cable).bending_stiffness_Nm2;
  const Quantity& q = bounds::kTorsionalStiffness;
  // An EI out of its bounds is reported already; GJ / (1 + nu) from it would say it again.
  const Quantity& ei = bounds::kBendingStiffness;
  if (!cable.shear_modulus_Pa && !(EI >= ei.min_si && EI <= ei.max_si)) return;
  const double GJ = cable_torsional_stiffness(cable);
  if (GJ >= q.min_si && GJ <= q.max_si) return;
  std::optional<Value> where;
  std::string formula;
  if (cable.shear_modulus_Pa) {
    where = map.get("shear_modulus");
    formula = fmt::format("with radius {} this modulus gives GJ = G pi r^4 / 2",
                          ctx.units.format_length(cable.radius_m));
  } else if (map.has("poisson_ratio")) {
    where = map.get("poisson_ratio");
    formula = "this ratio gives GJ = EI / (1 + nu)";
  } else {
    where = map.has("bending_stiffness") ? map.get("bending_stiffness") : map.get("youngs_modulus");
    formula = "with the default poisson_ratio 0.5 this gives GJ = EI / 1.5";
  }
  if (!where) return;
  report(ctx.diag, *where,
         fmt::format("{} = {:.3g} {}, outside the {:g} ... {:g} {} a torsional stiffness may "
                     "have",
                     formula, GJ, q.unit, q.min_si, q.max_si, q.unit));
}

}  // namespace

void parse_torsion(Context& ctx, const MapReader& map, CableSpec& cable) {
  Diagnostics& diag = ctx.diag;
  if (const auto v = map.get("model")) {
    if (const auto m = read_choice(diag, *v, {"torsion", "torsion_free"})) {
      cable.model = *m == "torsion" ? CableModelKind::kTorsion : CableModelKind::kTorsionFree;
    }
  }
  const auto given = given_torsion_keys(map);
  for (std::size_t i = 1; i < given.size(); ++i) {
    report(diag, given[i].second,
           fmt::format("'{}' and '{}' exclude each other: GJ comes from one of "
                       "'torsional_stiffness', 'shear_modulus' (with the radius) or "
                       "'poisson_ratio' (with EI)",
                       given[i].first, given[0].first));
  }
  if (given.size() > 1) return;
  // Stiffnesses are SI whatever `units:` says (N m^2, Pa).
  cable.torsional_stiffness_Nm2 =
      positive_number(diag, map.get("torsional_stiffness"), bounds::kTorsionalStiffness);
  cable.shear_modulus_Pa = positive_number(diag, map.get("shear_modulus"), bounds::kShearModulus);
  if (const auto v = map.get("poisson_ratio")) {
    if (const auto nu = read_poisson_ratio(diag, *v)) cable.poisson_ratio = *nu;
  }
  check_derived_torsional_stiffness(ctx, map, cable);
  // The torsion-free rod has no GJ; the key is harmless, but the user may expect it to act.
  if (cable.model == CableModelKind::kTorsionFree && !given.empty()) {
    diag.warning(given[0].second.mark(), given[0].second.path,
                 fmt::format("'{}' is ignored: a cable with 'model: torsion_free' has no "
                             "torsional stiffness (no twist, no torque)",
                             given[0].first));
  }
}

}  // namespace wiresim::job_detail
