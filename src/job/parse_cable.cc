// The `cables:` list: section properties, discretisation, contact, loads and limits per cable.
#include <algorithm>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include "contact/untrusted_file.h"
#include "job/cable_mesh.h"
#include "job/plausibility.h"
#include "job/sections.h"
#include "job/suggest.h"

namespace wiresim::job_detail {
namespace {

// `c` holds the defaults, "auto" values resolved.
ContactSpec parse_contact(Context& ctx, const Value& value, const CableContext& cc, ContactSpec c) {
  const MapReader map(ctx.diag, value,
                      {"enabled", "penalty", "bodies", "curvature_term", "gauss_points",
                       "ignore_near_attachments", "smoothing", "tolerance"});
  if (!map.is_map()) return c;
  if (const auto v = map.get("enabled")) {
    if (const auto b = read_bool(ctx.diag, *v)) c.enabled = *b;
  }
  if (const auto v = map.get("curvature_term")) {
    if (const auto b = read_bool(ctx.diag, *v)) c.curvature_term = *b;
  }
  if (const auto p = positive_number(ctx.diag, map.get("penalty"), bounds::kPenalty)) {
    c.penalty_N_m2 = *p;
  }
  if (const auto n = int_in_range(ctx.diag, map.get("gauss_points"), 1, 12)) c.gauss_points = *n;
  if (const auto v = map.get("ignore_near_attachments"); v && !v->is_word("auto")) {
    if (!v->is_number()) {
      report_expected(ctx.diag, *v, "'auto' or a length");
    } else if (const auto d = non_negative_number(ctx.diag, v, ctx.units.coordinate())) {
      c.ignore_near_attachments_m = *d;
    }
  }
  if (const auto v = map.get("smoothing"); v && !v->is_word("auto")) {
    if (!v->is_number()) {
      report_expected(ctx.diag, *v, "'auto' or a length");
    } else if (const auto d = non_negative_number(ctx.diag, v, ctx.units.coordinate())) {
      c.smoothing_m = *d;
    }
  }
  if (const auto v = map.get("tolerance"); v && !v->is_word("auto")) {
    if (v->is_word("off")) {
      c.tolerance_m = 0.0;
    } else if (!v->is_number()) {
      report_expected(ctx.diag, *v, "'auto', 'off' or a length");
    } else if (const auto d = positive_number(ctx.diag, v, ctx.units.coordinate())) {
      c.tolerance_m = *d;
    }
  }
  if (const auto v = map.get("bodies"); v && !v->is_word("all")) {
    if (!v->node.IsSequence()) {
      report_expected(ctx.diag, *v, "'all' or a sequence of body names");
      return c;
    }
    if (v->node.size() == 0) {
      report(ctx.diag, *v, "an empty list would mean no bodies; use 'enabled: false' instead");
    }
    std::vector<std::string_view> known;
    if (cc.body_names != nullptr) known.assign(cc.body_names->begin(), cc.body_names->end());
    std::set<std::string> seen;
    for (const Value& item : items(ctx.diag, *v)) {
      const auto name = read_string(ctx.diag, item);
      if (!name) continue;
      if (!seen.insert(*name).second) {
        report(ctx.diag, item, fmt::format("body '{}' is listed twice", excerpt(*name)));
      } else if (cc.body_names != nullptr && cc.body_names->count(*name) == 0) {
        const auto guess = closest_match(*name, known);
        report(ctx.diag, item,
               fmt::format("there is no body named '{}'{}", excerpt(*name),
                           guess           ? fmt::format(" (did you mean '{}'?)", *guess)
                           : known.empty() ? std::string(" (the job has no bodies)")
                                           : "; bodies are " + quoted_list(known)));
      }
      c.bodies.push_back(*name);
    }
  }
  return c;
}

void parse_loads(Context& ctx, const Value& value, std::optional<double> length_m,
                 CableSpec& cable) {
  const MapReader map(ctx.diag, value, {"line", "point"});
  if (!map.is_map()) return;
  if (const auto v = map.get("line")) {
    // One vector [fx, fy, fz], or a list of them (they add up), N/m in the world frame.
    const bool single = v->node.IsSequence() && v->node.size() > 0 && v->node[0].IsScalar();
    const std::vector<Value> list = single ? std::vector<Value>{*v} : items(ctx.diag, *v);
    for (const Value& f : list) {
      if (const auto force = read_vec3(ctx.diag, f, bounds::kLineLoad)) {
        cable.line_loads.push_back({*force});
      }
    }
  }
  if (const auto v = map.get("point")) {
    for (const Value& item : items(ctx.diag, *v)) {
      const MapReader pm(ctx.diag, item, {"s", "force", "moment"});
      if (!pm.is_map()) continue;
      const std::size_t before = ctx.diag.count();
      const auto sv = pm.require("s");
      const auto s = non_negative_number(ctx.diag, sv, ctx.units.coordinate());
      if (s && length_m && *s > *length_m * (1.0 + 1e-12)) {
        report(ctx.diag, *sv,
               fmt::format("s = {} lies beyond the cable's end (length {})",
                           ctx.units.format_length(*s), ctx.units.format_length(*length_m)));
      }
      const auto fv = pm.get("force");
      const auto mv = pm.get("moment");
      if (!fv && !mv) {
        report(ctx.diag, item, "a point load needs 'force' (N), 'moment' (N m) or both");
      }
      PointLoadSpec load;
      if (fv) {
        if (const auto force = read_vec3(ctx.diag, *fv, bounds::kForce)) load.force_N = *force;
      }
      if (mv) {
        if (const auto moment = read_vec3(ctx.diag, *mv, bounds::kMoment)) load.moment_Nm = *moment;
      }
      if (!s || ctx.diag.count() != before) continue;
      // The end of a cable of length L is written as L; s up to L (1 + 1e-12) is L itself.
      load.s_m = length_m ? std::min(*s, *length_m) : *s;
      cable.point_loads.push_back(load);
    }
  }
}

// EA and EI as the solver will use them (given, or from E and the radius) within their bounds:
// a section derived from in-bounds E and radius can still be far too weak or stiff to compute
// with (E = 1 Pa on a 1 µm radius gives EA = 3e-12 N). Reported at E, which made them.
void check_derived_stiffness(Context& ctx, const MapReader& map, const CableSpec& cable) {
  const auto E_value = map.get("youngs_modulus");
  if (!E_value || cable.youngs_modulus_Pa <= 0.0 || cable.radius_m <= 0.0) return;
  const double r = cable.radius_m;
  const double area = std::numbers::pi * r * r;
  const auto check = [&](bool given, double value, const Quantity& q, std::string_view name,
                         std::string_view formula) {
    if (given || (value >= q.min_si && value <= q.max_si)) return;
    report(ctx.diag, *E_value,
           fmt::format("with radius {} this modulus gives {} = {} = {:.3g} {}, outside the {:g} "
                       "... {:g} {} a cable section may have",
                       ctx.units.format_length(r), name, formula, value, q.unit, q.min_si, q.max_si,
                       q.unit));
  };
  check(cable.axial_stiffness_N.has_value(), cable.youngs_modulus_Pa * area,
        bounds::kAxialStiffness, "EA", "E pi r^2");
  check(cable.bending_stiffness_Nm2.has_value(), cable.youngs_modulus_Pa * area * r * r / 4.0,
        bounds::kBendingStiffness, "EI", "E pi r^4 / 4");
}

// The section: radius (or diameter), E or EA + EI, weight. Returns false on a problem.
void parse_section(Context& ctx, const MapReader& map, CableSpec& cable) {
  Diagnostics& diag = ctx.diag;
  const auto size_key = map.one_of({"radius", "diameter"}, true);
  if (size_key) {
    Quantity size = ctx.units.size();
    if (*size_key == "diameter") size.si_per_unit *= 0.5;  // bounds on the radius
    if (const auto r = positive_number(diag, map.get(*size_key), size)) cable.radius_m = *r;
  }
  // Stiffnesses and weights are SI whatever `units:` says (Pa, N, N m^2, N/m, kg/m).
  const auto E = positive_number(diag, map.get("youngs_modulus"), bounds::kYoungsModulus);
  const auto EA = positive_number(diag, map.get("axial_stiffness"), bounds::kAxialStiffness);
  const auto EI = positive_number(diag, map.get("bending_stiffness"), bounds::kBendingStiffness);
  cable.axial_stiffness_N = EA;
  cable.bending_stiffness_Nm2 = EI;
  if (E) {
    cable.youngs_modulus_Pa = *E;
  } else if (!map.has("youngs_modulus")) {
    if (!map.has("axial_stiffness") || !map.has("bending_stiffness")) {
      report(diag, map.self(),
             "missing stiffness: give 'youngs_modulus', or both 'axial_stiffness' and "
             "'bending_stiffness'");
    } else if (EA && cable.radius_m > 0.0) {
      // An equivalent modulus, so code that derives EA from E and the radius agrees.
      cable.youngs_modulus_Pa = *EA / (std::numbers::pi * cable.radius_m * cable.radius_m);
    }
  }
  check_derived_stiffness(ctx, map, cable);
  const auto weight_key = map.one_of({"weight_per_length", "mass_per_length"}, false);
  if (weight_key) {
    const Quantity& q =
        *weight_key == "mass_per_length" ? bounds::kMassPerLength : bounds::kWeightPerLength;
    if (const auto w = non_negative_number(diag, map.get(*weight_key), q)) {
      cable.weight_per_length_N_m = *w;
    }
  }
}

std::optional<CableSpec> parse_cable(Context& ctx, const Value& value, std::size_t index,
                                     const CableContext& cc) {
  const MapReader map(ctx.diag, value,
                      {"name", "length", "elements", "gauss_points", "radius", "diameter",
                       "youngs_modulus", "axial_stiffness", "bending_stiffness", "model",
                       "torsional_stiffness", "shear_modulus", "poisson_ratio", "weight_per_length",
                       "mass_per_length", "attachments", "contact", "loads", "limits"});
  if (!map.is_map()) return std::nullopt;
  const std::size_t before = ctx.diag.count();
  CableSpec cable;
  cable.name = fmt::format("cable_{}", index);
  cable.mark = ctx.diag.mark(value.mark(), value.path);
  if (const auto v = map.get("name")) {
    if (const auto s = read_string(ctx.diag, *v)) cable.name = *s;
  }
  const auto length_value = map.require("length");
  const auto length = positive_number(ctx.diag, length_value, ctx.units.size());
  if (length) cable.length_m = *length;
  if (const auto n = int_in_range(ctx.diag, map.get("elements"), 1, 100'000)) cable.elements = *n;
  if (const auto n = int_in_range(ctx.diag, map.get("gauss_points"), 1, 12))
    cable.gauss_points = *n;
  parse_section(ctx, map, cable);
  parse_torsion(ctx, map, cable);
  if (const auto v = map.require("attachments")) {
    if (auto a = parse_attachments(ctx, *v, cc, length, length_value))
      cable.attachments = std::move(*a);
  }
  // "auto" values are resolved here, once; job.json shows them as the run uses them.
  cable.contact.smoothing_m = 0.25 * cable.radius_m;
  cable.contact.tolerance_m = kDefaultContactTolerance * cable.radius_m;
  if (const auto v = map.get("contact")) cable.contact = parse_contact(ctx, *v, cc, cable.contact);
  if (const auto v = map.get("loads")) parse_loads(ctx, *v, length, cable);
  if (cable.elements < cable_spans(cable)) {
    report(ctx.diag, member_or_self(value, "elements"),
           fmt::format("{} element(s) cannot mesh the {} spans between the attachments{} and the "
                       "ends (the mesh has a node at every attachment{}): use at least {}",
                       cable.elements, cable_spans(cable),
                       cable.point_loads.empty() ? "" : ", point loads",
                       cable.point_loads.empty() ? "" : " and point load", cable_spans(cable)));
  }
  cable.limits = cc.job_limits;
  if (const auto v = map.get("limits")) cable.limits = parse_limits(ctx, *v, cc.job_limits);
  // "10d" becomes a length with this cable's diameter.
  if (cable.limits.min_bend_radius_diameters) {
    cable.limits.min_bend_radius_m = *cable.limits.min_bend_radius_diameters * 2.0 * cable.radius_m;
  }
  if (ctx.diag.count() != before) return std::nullopt;
  warn_implausible_section(ctx, map, cable);
  return cable;
}

}  // namespace

std::optional<std::vector<CableSpec>> parse_cables(Context& ctx, const Value& value,
                                                   const CableContext& cc) {
  const std::size_t before = ctx.diag.count();
  const std::vector<Value> list = items(ctx.diag, value);
  if (value.node.IsSequence() && list.empty())
    report(ctx.diag, value, "a job needs at least one cable");
  std::vector<CableSpec> cables;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    auto cable = parse_cable(ctx, list[i], i, cc);
    if (!cable) continue;
    if (!names.insert(cable->name).second) {
      report(ctx.diag, member_or_self(list[i], "name"),
             fmt::format("cable name '{}' is used twice", excerpt(cable->name)));
    }
    cables.push_back(std::move(*cable));
  }
  if (ctx.diag.count() != before) return std::nullopt;
  return cables;
}

}  // namespace wiresim::job_detail
