// The `limits:` block (job-wide, and per cable as overrides): pass/fail thresholds.
#include <charconv>
#include <system_error>

#include <fmt/format.h>

#include "job/sections.h"

namespace wiresim::job_detail {
namespace {

// `off` or an empty value clears a limit inherited from the job.
bool clears(const Value& v) {
  return v.is_null() || v.is_word("off");
}

// "10d": a multiple of the cable diameter. Returns the factor, nullopt if text is not that form.
std::optional<double> parse_diameters(const std::string& text) {
  if (text.size() < 2 || text.back() != 'd') return std::nullopt;
  double k = 0.0;
  const char* end = text.data() + text.size() - 1;
  const auto [ptr, ec] = std::from_chars(text.data(), end, k);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return k;
}

void read_min_bend_radius(Context& ctx, const Value& v, LimitsSpec& limits) {
  if (v.node.IsScalar() && v.node.Tag() == "?") {
    if (const auto k = parse_diameters(v.node.Scalar())) {
      if (!(*k > 0.0)) {
        report(ctx.diag, v, "must be positive, got " + as_written(v));
      } else if (!(*k <= bounds::kDiameters.max_si)) {
        report(
            ctx.diag, v,
            fmt::format("must be at most {:g}d, got {}", bounds::kDiameters.max_si, as_written(v)));
      } else {
        limits.min_bend_radius_diameters = *k;
        limits.min_bend_radius_m.reset();  // set per cable from its diameter
      }
      return;
    }
  }
  if (!v.is_number() || v.node.Tag() != "?") {
    report(
        ctx.diag, v,
        fmt::format("expected a length or a multiple of the cable diameter such as '10d', got {}",
                    describe(v.node)));
    return;
  }
  if (const auto x = positive_number(ctx.diag, v, ctx.units.size())) {
    limits.min_bend_radius_m = *x;
    limits.min_bend_radius_diameters.reset();
  }
}

}  // namespace

LimitsSpec parse_limits(Context& ctx, const Value& value, const LimitsSpec& base) {
  LimitsSpec limits = base;
  const MapReader map(ctx.diag, value,
                      {"min_bend_radius", "max_stress", "max_strain", "max_contact_force",
                       "max_clamp_force", "max_tautness", "max_twist_rate", "max_torque",
                       "min_clearance", "max_body_force", "min_cable_clearance", "max_slip"});
  if (!map.is_map()) return limits;
  if (const auto v = map.get("min_bend_radius")) {
    if (clears(*v)) {
      limits.min_bend_radius_m.reset();
      limits.min_bend_radius_diameters.reset();
    } else {
      read_min_bend_radius(ctx, *v, limits);
    }
  }
  // Forces, torques and stresses are SI whatever `units:` says (N, N m, Pa, N/m).
  const auto positive = [&](std::string_view key, std::optional<double>& field,
                            const Quantity& quantity) {
    const auto v = map.get(key);
    if (!v) return;
    if (clears(*v)) {
      field.reset();
    } else if (const auto x = positive_number(ctx.diag, v, quantity)) {
      field = *x;
    }
  };
  positive("max_stress", limits.max_stress_Pa, bounds::kStress);
  positive("max_strain", limits.max_strain, bounds::kStrain);
  positive("max_contact_force", limits.max_contact_force_N_m, bounds::kLineForce);
  positive("max_clamp_force", limits.max_clamp_force_N, bounds::kClampForce);
  // At most 1: the chord can never exceed the cable length (the bound says so).
  positive("max_tautness", limits.max_tautness, bounds::kTautness);
  // The twist rate in the file's angle unit per metre, also in a mm file: per-metre values stay
  // per metre (as max_contact_force is N/m), so the number does not depend on the length unit.
  positive("max_twist_rate", limits.max_twist_rate_radpm, ctx.units.twist_rate());
  positive("max_torque", limits.max_torque_Nm, bounds::kTorque);
  // The total contact force a body takes, N (max_contact_force is its largest line force).
  positive("max_body_force", limits.max_body_force_N, bounds::kClampForce);
  // The slip through a guide or ring, in the file's length unit.
  positive("max_slip", limits.max_slip_m, ctx.units.size());
  // Lengths of either sign in the file's length unit: negative allows contact (with a body, with
  // another cable) that deep.
  const auto clearance = [&](std::string_view key, std::optional<double>& field,
                             const char* expected) {
    const auto v = map.get(key);
    if (!v) return;
    if (clears(*v)) {
      field.reset();
    } else if (!v->is_number()) {
      report_expected(ctx.diag, *v, expected);
    } else if (const auto x = read_quantity(ctx.diag, *v, ctx.units.coordinate())) {
      field = *x;
    }
  };
  clearance("min_clearance", limits.min_clearance_m,
            "a length (negative allows contact), or 'off'");
  clearance("min_cable_clearance", limits.min_cable_clearance_m,
            "a length (negative allows cables to overlap that deep), or 'off'");
  return limits;
}

}  // namespace wiresim::job_detail
