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
      if (*k > 0.0) {
        limits.min_bend_radius_diameters = *k;
        limits.min_bend_radius_m.reset();  // set per cable from its diameter
      } else {
        report(ctx.diag, v, "must be positive, got " + v.node.Scalar());
      }
      return;
    }
  }
  double x = 0.0;
  const std::string& text = v.node.IsScalar() ? v.node.Scalar() : std::string();
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (!v.node.IsScalar() || v.node.Tag() != "?" || ec != std::errc() ||
      ptr != text.data() + text.size()) {
    report(
        ctx.diag, v,
        fmt::format("expected a length or a multiple of the cable diameter such as '10d', got {}",
                    describe(v.node)));
    return;
  }
  if (!require_positive(ctx.diag, v, x)) return;
  limits.min_bend_radius_m = x * ctx.units.length;
  limits.min_bend_radius_diameters.reset();
}

}  // namespace

LimitsSpec parse_limits(Context& ctx, const Value& value, const LimitsSpec& base) {
  LimitsSpec limits = base;
  const MapReader map(ctx.diag, value,
                      {"min_bend_radius", "max_stress", "max_strain", "max_contact_force",
                       "max_clamp_force", "max_tautness"});
  if (!map.is_map()) return limits;
  if (const auto v = map.get("min_bend_radius")) {
    if (clears(*v)) {
      limits.min_bend_radius_m.reset();
      limits.min_bend_radius_diameters.reset();
    } else {
      read_min_bend_radius(ctx, *v, limits);
    }
  }
  // Forces and stresses are SI whatever `units:` says (N, Pa, N/m).
  const auto positive = [&](std::string_view key, std::optional<double>& field) {
    const auto v = map.get(key);
    if (!v) return;
    if (clears(*v)) {
      field.reset();
    } else if (const auto x = positive_number(ctx.diag, v)) {
      field = *x;
    }
  };
  positive("max_stress", limits.max_stress_Pa);
  positive("max_strain", limits.max_strain);
  positive("max_contact_force", limits.max_contact_force_N_m);
  positive("max_clamp_force", limits.max_clamp_force_N);
  positive("max_tautness", limits.max_tautness);
  if (const auto v = map.get("max_tautness");
      v && limits.max_tautness && *limits.max_tautness > 1.0) {
    report(
        ctx.diag, *v,
        "must be at most 1 (the chord can never exceed the cable length), got " + v->node.Scalar());
    limits.max_tautness.reset();
  }
  return limits;
}

}  // namespace wiresim::job_detail
