// A cable's attachments: where it is clamped or pinned, at which arc length, and whether the
// cable is long enough to reach from one to the next when the motion starts.
#include <set>

#include <fmt/format.h>

#include "contact/untrusted_file.h"
#include "job/sections.h"

namespace wiresim::job_detail {
namespace {

struct Parsed {
  AttachmentSpec spec;
  std::optional<Value> s_value;  // written s, if any
  Value where;                   // the attachment mapping
};

bool parse_path(Context& ctx, const Value& value, AttachmentSpec& a) {
  const std::size_t before = ctx.diag.count();
  const std::vector<Value> keys = items(ctx.diag, value);
  if (value.node.IsSequence() && keys.size() < 2) {
    report(ctx.diag, value,
           "a path needs at least two keys (one key is a fixed attachment: use "
           "'position')");
  }
  std::optional<bool> with_tangent;
  for (const Value& k : keys) {
    const MapReader map(ctx.diag, k, {"time", "position", "tangent"});
    if (!map.is_map()) continue;
    AttachmentKey key;
    const auto tv = map.require("time");
    // A plain double and a flag: GCC's -Wmaybe-uninitialized misreads an optional<double> here.
    const std::optional<double> t_read = non_negative_number(ctx.diag, tv, bounds::kTime);
    const bool has_t = t_read.has_value();
    const double t = t_read.value_or(0.0);
    if (has_t && !a.path.empty() && !(t > a.path.back().time_s)) {
      report(
          ctx.diag, *tv,
          fmt::format("time {} is not after the previous key's {} (times must increase strictly)",
                      as_written(*tv), a.path.back().time_s));
    } else if (has_t && !a.path.empty() && t - a.path.back().time_s < bounds::kMinTimeStep_s) {
      report(ctx.diag, *tv,
             fmt::format("time {} is only {:.3g} s after the previous key's {}: keys must be at "
                         "least {:g} s apart",
                         as_written(*tv), t - a.path.back().time_s, a.path.back().time_s,
                         bounds::kMinTimeStep_s));
    }
    const auto pv = map.require("position");
    const auto p = pv ? read_vec3(ctx.diag, *pv, ctx.units.coordinate()) : std::nullopt;
    const auto dv = map.get("tangent");
    if (with_tangent && *with_tangent != dv.has_value()) {
      report(ctx.diag, dv ? *dv : k,
             "either every path key has a tangent (a moving clamp) or none has (a moving pin)");
    }
    if (!with_tangent) with_tangent = dv.has_value();
    if (dv) key.tangent_W = read_direction(ctx.diag, *dv);
    if (!has_t || !p || (dv && !key.tangent_W)) continue;
    key.time_s = t;
    key.p_W = *p;
    a.path.push_back(key);
  }
  if (ctx.diag.count() != before) return false;
  a.p_L = a.path.front().p_W;
  a.tangent_L = a.path.front().tangent_W;
  return true;
}

// `type` and `roll`: how the attachment holds the cable. has_tangent: whether it gives a tangent
// (every path key, for a path), nullopt when that is unknown because its path is broken.
void parse_kind(Context& ctx, const MapReader& map, std::optional<bool> has_tangent,
                AttachmentSpec& a) {
  const bool path = map.has("path");
  std::optional<AttachmentKind> kind;
  const auto type_value = map.get("type");
  if (!type_value) {
    // Without a type, the tangent says it (as before types existed).
    if (has_tangent) kind = *has_tangent ? AttachmentKind::kClamp : AttachmentKind::kPin;
  } else if (const auto word =
                 read_choice(ctx.diag, *type_value,
                             {"clamp", "pin", "swivel", "guide", "ring", "retraction"})) {
    kind = *word == "clamp"    ? AttachmentKind::kClamp
           : *word == "pin"    ? AttachmentKind::kPin
           : *word == "swivel" ? AttachmentKind::kSwivel
           : *word == "guide"  ? AttachmentKind::kGuide
           : *word == "ring"   ? AttachmentKind::kRing
                               : AttachmentKind::kRetraction;
    const bool positional = *kind == AttachmentKind::kPin || *kind == AttachmentKind::kRing;
    if (has_tangent && !positional && !*has_tangent) {
      report(ctx.diag, *type_value,
             fmt::format("a {} holds the tangent direction: give 'tangent'{}", *word,
                         path ? " in every path key" : ""));
    } else if (has_tangent && positional && *has_tangent) {
      report(ctx.diag, *type_value,
             fmt::format("a {} holds the position only: remove the tangent{}, or use {}", *word,
                         path ? "s of the path keys" : "",
                         *kind == AttachmentKind::kPin
                             ? "'type: clamp' or 'type: swivel', which hold it"
                             : "'type: guide', which holds it"));
    }
  }
  if (kind) a.kind = *kind;
  const auto roll_value = map.get("roll");
  if (!roll_value) return;
  const auto roll = read_quantity(ctx.diag, *roll_value, ctx.units.angles());
  if (!roll || !kind) return;
  if (*kind == AttachmentKind::kClamp) {
    a.roll_rad = *roll;
    return;
  }
  // Only a clamp grips the cross-section; the others let it turn freely.
  const std::string what = *kind == AttachmentKind::kSwivel       ? "a swivel"
                           : *kind == AttachmentKind::kGuide      ? "a guide"
                           : *kind == AttachmentKind::kRing       ? "a ring"
                           : *kind == AttachmentKind::kRetraction ? "a retraction device"
                           : type_value                           ? "a pin"
                                        : "an attachment without a tangent (a pin)";
  report(ctx.diag, *roll_value,
         fmt::format("{} lets the cable turn about its axis, so there is nothing to roll: 'roll' "
                     "is for clamps",
                     what));
}

// `pull`, `spring_rate` and `stroke` of a retraction device (after parse_kind).
void parse_retraction(Context& ctx, const MapReader& map, AttachmentSpec& a) {
  const auto pull_value = map.get("pull");
  const auto rate_value = map.get("spring_rate");
  const auto stroke_value = map.get("stroke");
  if (a.kind != AttachmentKind::kRetraction) {
    for (const auto& v : {pull_value, rate_value, stroke_value}) {
      if (v) {
        report(ctx.diag, *v,
               fmt::format("'{}' is for retraction devices ('type: retraction')",
                           v->path.substr(v->path.rfind('.') + 1)));
      }
    }
    return;
  }
  if (const auto pull = non_negative_number(ctx.diag, map.require("pull"), bounds::kForce)) {
    a.pull_N = *pull;
  }
  if (const auto rate = non_negative_number(ctx.diag, rate_value, bounds::kSpringRate)) {
    a.spring_rate_N_m = *rate;
  }
  const auto sv = map.require("stroke");
  if (!sv) return;
  const auto stroke = read_numbers(ctx.diag, *sv, 2, ctx.units.coordinate());
  if (!stroke) return;
  if ((*stroke)[0] < 0.0 || !((*stroke)[0] < (*stroke)[1])) {
    report(
        ctx.diag, *sv,
        fmt::format("stroke [{}, {}] is the length of cable inside the device: 0 <= min < max",
                    ctx.units.format_length((*stroke)[0]), ctx.units.format_length((*stroke)[1])));
    return;
  }
  a.stroke_min_m = (*stroke)[0];
  a.stroke_max_m = (*stroke)[1];
}

// `travel` and `swivel` of a guide or ring (after parse_kind).
void parse_sliding(Context& ctx, const MapReader& map, AttachmentSpec& a) {
  const auto travel_value = map.get("travel");
  const auto swivel_value = map.get("swivel");
  if (a.kind != AttachmentKind::kGuide && a.kind != AttachmentKind::kRing) {
    for (const auto& v : {travel_value, swivel_value}) {
      if (v) {
        report(ctx.diag, *v,
               fmt::format("'{}' is for guides and rings ('type: guide' or 'type: ring')",
                           v->path.substr(v->path.rfind('.') + 1)));
      }
    }
    return;
  }
  if (swivel_value) {
    const auto swivel = read_bool(ctx.diag, *swivel_value);
    if (swivel && a.kind == AttachmentKind::kRing) {
      report(ctx.diag, *swivel_value, "a ring always lets the cable turn: remove 'swivel'");
    } else if (swivel && !*swivel) {
      report(ctx.diag, *swivel_value,
             "a guide that grips the cable's roll while it slides ('swivel: false') is not "
             "supported yet: guides let the cable turn about its axis (remove 'swivel', or use "
             "'type: clamp' where the roll must be held)");
    }
  }
  if (!travel_value) return;
  const auto travel = read_numbers(ctx.diag, *travel_value, 2, ctx.units.coordinate());
  if (!travel) return;
  const double lo = (*travel)[0];
  const double hi = (*travel)[1];
  if (lo > hi) {
    report(ctx.diag, *travel_value,
           fmt::format("travel [{}, {}]: the minimum is above the maximum",
                       ctx.units.format_length(lo), ctx.units.format_length(hi)));
  } else if (lo > 0.0 || hi < 0.0) {
    report(ctx.diag, *travel_value,
           fmt::format("travel [{}, {}] is the slip from the mounting arc length 's', so it must "
                       "contain 0 (min <= 0 <= max)",
                       ctx.units.format_length(lo), ctx.units.format_length(hi)));
  } else {
    a.travel_min_m = lo;
    a.travel_max_m = hi;
  }
}

std::optional<Parsed> parse_attachment(Context& ctx, const Value& value, std::size_t index,
                                       const CableContext& cc) {
  const MapReader map(ctx.diag, value,
                      {"name", "type", "link", "position", "tangent", "roll", "s", "path", "travel",
                       "swivel", "pull", "spring_rate", "stroke"});
  if (!map.is_map()) return std::nullopt;
  const std::size_t before = ctx.diag.count();
  Parsed out{AttachmentSpec{}, map.get("s"), value};
  AttachmentSpec& a = out.spec;
  a.name = fmt::format("attachment_{}", index);
  a.mark = ctx.diag.mark(value.mark(), value.path);
  if (const auto v = map.get("name")) {
    if (const auto s = read_string(ctx.diag, *v)) a.name = *s;
  }
  if (const auto link = parse_link(ctx, map.get("link"), cc.links)) a.link = *link;
  bool path_ok = false;
  if (const auto pv = map.get("path")) {
    if (a.link != kWorldLink) {
      report(ctx.diag, *pv,
             "only a world attachment ('link: world') can move along a path; a link "
             "attachment moves with its link");
    }
    for (std::string_view key : {"position", "tangent"}) {
      if (const auto v = map.get(key)) {
        report(ctx.diag, *v,
               fmt::format("'{}' and 'path' exclude each other: the first path key is the start",
                           key));
      }
    }
    path_ok = ctx.diag.count() == before && parse_path(ctx, *pv, a);
  } else {
    if (const auto v = map.require("position")) {
      if (const auto p = read_vec3(ctx.diag, *v, ctx.units.coordinate())) a.p_L = *p;
    }
    if (const auto v = map.get("tangent")) a.tangent_L = read_direction(ctx.diag, *v);
  }
  if (out.s_value) {
    if (const auto s = non_negative_number(ctx.diag, out.s_value, ctx.units.coordinate())) {
      a.s_m = *s;
    }
  }
  std::optional<bool> has_tangent;
  if (!map.has("path")) {
    has_tangent = map.has("tangent");
  } else if (path_ok) {
    has_tangent = a.tangent_L.has_value();
  }
  parse_kind(ctx, map, has_tangent, a);
  parse_sliding(ctx, map, a);
  parse_retraction(ctx, map, a);
  if (ctx.diag.count() != before) return std::nullopt;
  return out;
}

// World position of an attachment when the motion starts; nullopt when the link poses are unknown.
std::optional<Eigen::Vector3d> start_position(const AttachmentSpec& a, const CableContext& cc) {
  if (a.link == kWorldLink) return a.p_L;
  if (static_cast<std::size_t>(a.link) >= cc.X_WL_start.size()) return std::nullopt;
  return Eigen::Vector3d(cc.X_WL_start[static_cast<std::size_t>(a.link)] * a.p_L);
}

// The arc lengths a sliding attachment's travel reaches stay on the cable and short of the
// previous attachment (its own travel's reach, when it slides too). The next attachment checks
// against this one. False (reported) when they do not.
bool check_travel(Context& ctx, const Parsed& p, const Parsed* previous,
                  std::optional<double> length_m) {
  const AttachmentSpec& a = p.spec;
  const auto reach_below = [](const AttachmentSpec& x) {
    return x.s_m + x.travel_min_m.value_or(0.0);
  };
  const auto reach_above = [](const AttachmentSpec& x) {
    return x.s_m + x.travel_max_m.value_or(0.0);
  };
  const char* key = a.kind == AttachmentKind::kRetraction ? "stroke" : "travel";
  const Value where = member_or_self(p.where, key);
  if (a.travel_min_m && reach_below(a) < 0.0) {
    report(ctx.diag, where,
           fmt::format("travel takes the arc length at '{}' to {}, before the cable's start",
                       a.name, ctx.units.format_length(reach_below(a))));
    return false;
  }
  if (a.travel_max_m && length_m && reach_above(a) > *length_m) {
    report(ctx.diag, where,
           fmt::format("travel takes the arc length at '{}' to {}, beyond the cable's end ({})",
                       a.name, ctx.units.format_length(reach_above(a)),
                       ctx.units.format_length(*length_m)));
    return false;
  }
  if (previous && (a.travel_min_m || previous->spec.travel_max_m) &&
      !(reach_below(a) > reach_above(previous->spec))) {
    report(ctx.diag, where,
           fmt::format("the travels of '{}' and '{}' overlap: the arc length at '{}' can reach {}, "
                       "the one at '{}' {}",
                       previous->spec.name, a.name, previous->spec.name,
                       ctx.units.format_length(reach_above(previous->spec)), a.name,
                       ctx.units.format_length(reach_below(a))));
    return false;
  }
  return true;
}

// A retraction device holds a cable end: it is the first or the last attachment, and the cable
// it holds inside at mounting is within its stroke. Its stroke then gives its travel (the arc
// length at the entrance is the cable's length less the length inside, or that length), which
// check_travel() checks against the cable and the neighbour. False (reported) otherwise.
bool check_retraction(Context& ctx, Parsed& p, bool first, bool last,
                      std::optional<double> length_m) {
  AttachmentSpec& a = p.spec;
  if (a.kind != AttachmentKind::kRetraction || !length_m) return true;
  if (!first && !last) {
    report(ctx.diag, member_or_self(p.where, "type"),
           "a retraction device holds a cable end: it must be the first or the last attachment");
    return false;
  }
  if (first && last) return true;  // a lone attachment: reported as such
  const double inside = last ? *length_m - a.s_m : a.s_m;
  if (!(inside >= a.stroke_min_m && inside <= a.stroke_max_m) || !(inside > 0.0)) {
    report(ctx.diag, member_or_self(p.where, "stroke"),
           fmt::format("the mounted cable has {} inside the device (its length {} the entrance at "
                       "s = {}), outside the stroke [{}, {}] (and it must be more than 0)",
                       ctx.units.format_length(inside), last ? "beyond" : "before",
                       ctx.units.format_length(a.s_m), ctx.units.format_length(a.stroke_min_m),
                       ctx.units.format_length(a.stroke_max_m)));
    return false;
  }
  a.travel_min_m = last ? *length_m - a.stroke_max_m - a.s_m : a.stroke_min_m - a.s_m;
  a.travel_max_m = last ? *length_m - a.stroke_min_m - a.s_m : a.stroke_max_m - a.s_m;
  return true;
}

}  // namespace

std::optional<std::vector<AttachmentSpec>> parse_attachments(
    Context& ctx, const Value& value, const CableContext& cc, std::optional<double> length_m,
    const std::optional<Value>& length_value) {
  const std::size_t before = ctx.diag.count();
  const std::vector<Value> list = items(ctx.diag, value);
  if (value.node.IsSequence() && list.empty()) {
    report(ctx.diag, value, "a cable needs at least one attachment, got none");
  }
  std::vector<std::optional<Parsed>> parsed;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    parsed.push_back(parse_attachment(ctx, list[i], i, cc));
    if (parsed.back() && !names.insert(parsed.back()->spec.name).second) {
      report(ctx.diag, member_or_self(list[i], "name"),
             fmt::format("attachment name '{}' is used twice in this cable",
                         excerpt(parsed.back()->spec.name)));
    }
  }
  // A lone attachment leaves the cable a free end (a hose hanging from the tool). Only a clamp
  // holds it soundly: about a lone pin the cable could swing freely, and about a lone swivel turn
  // freely about the swivel's axis (with no weight, or along that axis, no position is preferred).
  if (list.size() == 1 && parsed[0] && parsed[0]->spec.kind != AttachmentKind::kClamp) {
    const AttachmentKind kind = parsed[0]->spec.kind;
    const char* what = kind == AttachmentKind::kPin      ? "pin"
                       : kind == AttachmentKind::kSwivel ? "swivel"
                       : kind == AttachmentKind::kGuide  ? "guide"
                       : kind == AttachmentKind::kRing   ? "ring"
                                                         : "retraction device";
    const char* how = kind == AttachmentKind::kPin      ? "swing"
                      : kind == AttachmentKind::kSwivel ? "turn"
                                                        : "slide out";
    report(ctx.diag, member_or_self(list[0], "type"),
           fmt::format("a cable with one attachment hangs from it, so it must be a clamp ('type: "
                       "clamp' with a 'tangent'): a lone {} would let the cable {} freely",
                       what, how));
    parsed[0].reset();
  }
  // Arc lengths: ends default to 0 and the length; every other one must be written.
  // A lone attachment is the first: at s = 0 unless written.
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    if (!parsed[i] || parsed[i]->s_value) continue;
    if (i == 0) {
      parsed[i]->spec.s_m = 0.0;
    } else if (i + 1 == parsed.size()) {
      if (length_m) {
        parsed[i]->spec.s_m = *length_m;
      } else {
        parsed[i].reset();  // the length has its own report; nothing to compare against
      }
    } else {
      report(ctx.diag, list[i],
             "an attachment between the first and the last needs 's' (its arc length)");
      parsed[i].reset();
    }
  }
  const Parsed* previous = nullptr;
  for (std::optional<Parsed>& p : parsed) {
    if (!p) {
      previous = nullptr;
      continue;
    }
    // A bad s is reported once and then skipped: the next one is compared with the last good one.
    if (p->s_value && length_m && p->spec.s_m > *length_m * (1.0 + 1e-12)) {
      report(ctx.diag, *p->s_value,
             fmt::format("s = {} lies beyond the cable's end (length {})",
                         ctx.units.format_length(p->spec.s_m), ctx.units.format_length(*length_m)));
      continue;
    }
    if (previous && !(p->spec.s_m - previous->spec.s_m >= bounds::kMinSize_m)) {
      report(ctx.diag, p->s_value ? *p->s_value : p->where,
             fmt::format("s = {} is not after the previous attachment's s = {} (attachments are "
                         "listed in increasing s, at least 1 µm apart)",
                         ctx.units.format_length(p->spec.s_m),
                         ctx.units.format_length(previous->spec.s_m)));
      continue;
    }
    if (!check_retraction(ctx, *p, &p == &parsed.front(), &p == &parsed.back(), length_m)) {
      continue;
    }
    if (!check_travel(ctx, *p, previous, length_m)) continue;
    if (previous) {
      const auto pa = start_position(previous->spec, cc);
      const auto pb = start_position(p->spec, cc);
      const double available = p->spec.s_m - previous->spec.s_m;
      if (pa && pb && (*pb - *pa).norm() > available * (1.0 + 1e-9)) {
        // Point at what to change: the written s, else the cable length (the last s defaults to
        // it).
        const Value& where = p->s_value ? *p->s_value : (length_value ? *length_value : p->where);
        report(ctx.diag, where,
               fmt::format("the cable between '{}' (s = {}) and '{}' (s = {}) is {} long, but they "
                           "are {} apart when the motion starts",
                           previous->spec.name, ctx.units.format_length(previous->spec.s_m),
                           p->spec.name, ctx.units.format_length(p->spec.s_m),
                           ctx.units.format_length(available),
                           ctx.units.format_length((*pb - *pa).norm())));
      }
    }
    previous = &*p;
  }
  if (ctx.diag.count() != before) return std::nullopt;
  std::vector<AttachmentSpec> out;
  for (std::optional<Parsed>& p : parsed) {
    if (!p) return std::nullopt;  // left out because of a problem reported elsewhere
    out.push_back(std::move(p->spec));
  }
  return out;
}

}  // namespace wiresim::job_detail
