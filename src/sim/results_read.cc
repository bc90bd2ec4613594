// read_results(): a results.json is checked completely before anything uses it. The renderer
// and the reports index arrays by the counts in it, so a file that was edited, truncated or
// written by something else must be refused here, naming the place, rather than read past.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "contact/stl_reader.h"
#include "sim/results_json.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kIntMax = std::numeric_limits<int>::max();

// A place in the document as a chain up to the root, turned into text
// ("steps[12].cables[0].nodes[3][1]") only when something is wrong there.
struct Loc {
  const Loc* parent = nullptr;  // null: the document itself
  std::string_view key;         // empty: an array element
  size_t index = 0;

  [[nodiscard]] Loc operator[](std::string_view k) const { return Loc{this, k, 0}; }
  [[nodiscard]] Loc operator[](size_t i) const { return Loc{this, {}, i}; }
  [[nodiscard]] std::string str() const {
    if (parent == nullptr) return "";
    std::string s = parent->str();
    if (key.empty()) return s + fmt::format("[{}]", index);
    return s.empty() ? std::string(key) : s + "." + std::string(key);
  }
};

// A JSON value for a message: its type, and the value itself when it is short.
std::string found(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return j.get<bool>() ? "true" : "false";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return j.dump();
    case json::value_t::string: {
      std::string text = j.get<std::string>();
      if (text.size() > 40) {
        size_t cut = 40;
        while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xc0) == 0x80) --cut;
        text = text.substr(0, cut) + "...";
      }
      return "\"" + text + "\"";
    }
    case json::value_t::array:
      return fmt::format("an array of {}", j.size());
    case json::value_t::object:
      return "an object";
    default:
      return "a value of another kind";
  }
}

// Which phases may follow which: the run goes weight, init, motion.
int phase_rank(Phase phase) {
  switch (phase) {
    case Phase::kWeight:
      return 0;
    case Phase::kInit:
      return 1;
    case Phase::kMotion:
      return 2;
  }
  return 0;
}

// A member of an object together with its location.
struct Field {
  const json& value;
  Loc loc;
};

class Reader {
 public:
  explicit Reader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const Loc& loc, const std::string& problem) const {
    throw ResultsError(file_, loc.str(), problem);
  }

  const json& object(const json& j, const Loc& loc) const {
    if (!j.is_object()) fail(loc, "expected an object, found " + found(j));
    return j;
  }
  const json& array(const json& j, const Loc& loc) const {
    if (!j.is_array()) fail(loc, "expected an array, found " + found(j));
    return j;
  }
  // An array of exactly `size` entries; `why` says where the count comes from.
  const json& array(const json& j, const Loc& loc, size_t size, const std::string& why) const {
    array(j, loc);
    if (j.size() != size) {
      fail(loc, fmt::format("expected {} entries ({}), found {}", size, why, j.size()));
    }
    return j;
  }
  // A required member of an object (the object itself already checked).
  Field field(const json& object, const Loc& loc, std::string_view key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(loc[key], "is missing (a required key)");
    return Field{*it, loc[key]};
  }
  // An optional member: null when absent.
  static const json* optional(const json& object, std::string_view key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  double number(const json& j, const Loc& loc) const {
    if (!j.is_number()) fail(loc, "expected a number, found " + found(j));
    const double x = j.get<double>();
    if (!std::isfinite(x)) fail(loc, "expected a finite number, found " + found(j));
    return x;
  }
  double number(const Field& f) const { return number(f.value, f.loc); }
  double number(const Field& f, double lo, double hi, const char* range) const {
    const double x = number(f);
    if (!(x >= lo && x <= hi)) fail(f.loc, fmt::format("expected {}, found {}", range, x));
    return x;
  }
  double positive(const Field& f, const char* what) const {
    const double x = number(f);
    if (!(x > 0.0)) fail(f.loc, fmt::format("expected {} > 0, found {}", what, x));
    return x;
  }
  double non_negative(const Field& f, const char* what) const {
    const double x = number(f);
    if (!(x >= 0.0)) fail(f.loc, fmt::format("expected {} >= 0, found {}", what, x));
    return x;
  }
  // The bend radius: null stands for +infinity (a straight section), else finite and > 0.
  double radius_or_null(const Field& f) const {
    if (f.value.is_null()) return std::numeric_limits<double>::infinity();
    const double x = number(f);
    if (!(x > 0.0)) fail(f.loc, fmt::format("expected a positive radius or null, found {}", x));
    return x;
  }

  int integer(const Field& f, std::int64_t lo, std::int64_t hi) const {
    const json& j = f.value;
    if (!j.is_number_integer()) fail(f.loc, "expected an integer, found " + found(j));
    // Unsigned beyond int64 (nlohmann keeps those apart) is out of every range here.
    const bool in_range = j.is_number_unsigned()
                              ? j.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi) &&
                                    static_cast<std::int64_t>(j.get<std::uint64_t>()) >= lo
                              : j.get<std::int64_t>() >= lo && j.get<std::int64_t>() <= hi;
    if (!in_range) {
      fail(f.loc, fmt::format("expected an integer from {} to {}, found {}", lo, hi, j.dump()));
    }
    return static_cast<int>(j.get<std::int64_t>());
  }
  int count(const Field& f) const { return integer(f, 0, kIntMax); }

  std::string text(const Field& f) const {
    if (!f.value.is_string()) fail(f.loc, "expected a string, found " + found(f.value));
    return f.value.get<std::string>();
  }
  std::string name(const Field& f) const {
    std::string s = text(f);
    if (s.empty()) fail(f.loc, "expected a name, found an empty string");
    return s;
  }
  bool boolean(const Field& f) const {
    if (!f.value.is_boolean()) fail(f.loc, "expected true or false, found " + found(f.value));
    return f.value.get<bool>();
  }
  Eigen::Vector3d vec3(const json& j, const Loc& loc) const {
    array(j, loc, 3, "x, y, z");
    return {number(j[0], loc[size_t{0}]), number(j[1], loc[size_t{1}]),
            number(j[2], loc[size_t{2}])};
  }
  Eigen::Vector3d vec3(const Field& f) const { return vec3(f.value, f.loc); }

 private:
  fs::path file_;
};

// "type" of an attachment; `clamp` (read before it) must say the same: a clamp and a swivel hold
// the tangent, a pin does not.
AttachmentKind attachment_kind(const Reader& r, const Field& f, bool clamp) {
  const std::string name = r.text(f);
  AttachmentKind kind = AttachmentKind::kPin;
  if (name == "clamp") {
    kind = AttachmentKind::kClamp;
  } else if (name == "swivel") {
    kind = AttachmentKind::kSwivel;
  } else if (name == "guide") {
    kind = AttachmentKind::kGuide;
  } else if (name == "ring") {
    kind = AttachmentKind::kRing;
  } else if (name == "retraction") {
    kind = AttachmentKind::kRetraction;
  } else if (name != "pin") {
    r.fail(f.loc,
           "expected \"clamp\", \"pin\", \"swivel\", \"guide\", \"ring\" or \"retraction\", "
           "found " +
               found(f.value));
  }
  const bool holds_tangent = kind != AttachmentKind::kPin && kind != AttachmentKind::kRing;
  if (holds_tangent != clamp) {
    r.fail(f.loc, fmt::format("\"{}\" contradicts \"clamp\": {} (a clamp, a swivel, a guide and "
                              "a retraction device hold the tangent, a pin and a ring do not)",
                              name, clamp ? "true" : "false"));
  }
  return kind;
}

ResultsCable cable_record(const Reader& r, const json& j, const Loc& loc) {
  r.object(j, loc);
  ResultsCable c;
  c.name = r.name(r.field(j, loc, "name"));
  c.radius_m = r.positive(r.field(j, loc, "radius"), "a radius");
  c.length_m = r.positive(r.field(j, loc, "length"), "a length");
  // Bounded before any count is derived from it (4 elements + 1 sections must not overflow).
  c.elements = r.integer(r.field(j, loc, "elements"), 1, kMaxResultsElements);
  const double slack = 1e-9 * c.length_m;
  const Field node_s = r.field(j, loc, "node_s");
  r.array(node_s.value, node_s.loc, static_cast<size_t>(c.elements) + 1, "elements + 1");
  for (size_t i = 0; i < node_s.value.size(); ++i) {
    const double s = r.number(node_s.value[i], node_s.loc[i]);
    if (!c.node_s_m.empty() && !(s > c.node_s_m.back())) {
      r.fail(node_s.loc[i], fmt::format("{} m is not after the previous node's {} m (nodes run "
                                        "along the cable)",
                                        s, c.node_s_m.back()));
    }
    c.node_s_m.push_back(s);
  }
  if (std::abs(c.node_s_m.front()) > slack) {
    r.fail(
        node_s.loc[size_t{0}],
        fmt::format("the first node is at {} m, not at the cable's start (0)", c.node_s_m.front()));
  }
  if (std::abs(c.node_s_m.back() - c.length_m) > slack) {
    r.fail(node_s.loc[c.node_s_m.size() - 1],
           fmt::format("the last node is at {} m, not at the cable's end ({} m)", c.node_s_m.back(),
                       c.length_m));
  }
  const Field attachments = r.field(j, loc, "attachments");
  r.array(attachments.value, attachments.loc);
  if (attachments.value.empty()) r.fail(attachments.loc, "expected at least one attachment");
  for (size_t i = 0; i < attachments.value.size(); ++i) {
    const json& a = attachments.value[i];
    const Loc at = attachments.loc[i];
    r.object(a, at);
    ResultsAttachment x;
    x.name = r.name(r.field(a, at, "name"));
    const Field s = r.field(a, at, "s");
    x.s_m = r.number(s, -slack, c.length_m + slack, "an arc length on the cable (0 to its length)");
    // The mesh has a node at every attachment, which acts there (job/cable_mesh.h), and the
    // attachments run along the cable.
    const auto node = std::lower_bound(c.node_s_m.begin(), c.node_s_m.end(), x.s_m - slack);
    if (node == c.node_s_m.end() || std::abs(*node - x.s_m) > slack) {
      r.fail(s.loc, fmt::format("{} m is not the arc length of a node (the mesh has a node at "
                                "every attachment)",
                                x.s_m));
    }
    if (!c.attachments.empty() && !(x.s_m > c.attachments.back().s_m)) {
      r.fail(s.loc, fmt::format("{} m is not after the previous attachment's {} m (attachments "
                                "run along the cable)",
                                x.s_m, c.attachments.back().s_m));
    }
    x.link = r.integer(r.field(a, at, "link"), kWorldLink, kIntMax);
    const Field clamp = r.field(a, at, "clamp");
    x.clamp = r.boolean(clamp);
    x.kind = x.clamp ? AttachmentKind::kClamp : AttachmentKind::kPin;
    if (r.optional(a, "type")) x.kind = attachment_kind(r, r.field(a, at, "type"), x.clamp);
    // Retraction devices since the stroke limits were recorded; older files: 0, 0 (unknown).
    if (x.kind == AttachmentKind::kRetraction && r.optional(a, "stroke")) {
      const Field stroke = r.field(a, at, "stroke");
      r.array(stroke.value, stroke.loc, 2, "2 (min, max)");
      x.stroke_min_m = r.number(stroke.value[size_t{0}], stroke.loc[size_t{0}]);
      x.stroke_max_m = r.number(stroke.value[size_t{1}], stroke.loc[size_t{1}]);
      if (!(x.stroke_min_m >= 0.0 && x.stroke_min_m < x.stroke_max_m)) {
        r.fail(stroke.loc, fmt::format("the stroke [{}, {}] m is not 0 <= min < max",
                                       x.stroke_min_m, x.stroke_max_m));
      }
    }
    c.attachments.push_back(std::move(x));
  }
  return c;
}

RunSummary summary(const Reader& r, const json& j, const Loc& loc) {
  r.object(j, loc);
  RunSummary s;
  const Field status = r.field(j, loc, "status");
  const std::string text = r.text(status);
  if (text != "ok" && text != "failed") {
    r.fail(status.loc, "expected \"ok\" or \"failed\", found " + found(status.value));
  }
  s.ok = text == "ok";
  if (!s.ok) s.failure = r.text(r.field(j, loc, "failure"));
  s.steps = r.count(r.field(j, loc, "steps"));
  s.motion_steps = r.count(r.field(j, loc, "motion_steps"));
  s.newton_iterations = r.count(r.field(j, loc, "newton_iterations"));
  s.motion_newton_iterations = r.count(r.field(j, loc, "motion_newton_iterations"));
  r.non_negative(r.field(j, loc, "iterations_per_motion_step"), "a mean");
  s.cutbacks = r.count(r.field(j, loc, "cutbacks"));
  // Added in later versions of the writer: 0 in files from before.
  if (r.optional(j, "unstable_steps"))
    s.unstable_steps = r.count(r.field(j, loc, "unstable_steps"));
  if (r.optional(j, "snap_throughs")) s.snap_throughs = r.count(r.field(j, loc, "snap_throughs"));
  if (r.optional(j, "augmentations")) s.augmentations = r.count(r.field(j, loc, "augmentations"));
  if (r.optional(j, "motion_augmentations")) {
    s.motion_augmentations = r.count(r.field(j, loc, "motion_augmentations"));
  }
  if (r.optional(j, "motion_snap_throughs")) {
    s.motion_snap_throughs = r.count(r.field(j, loc, "motion_snap_throughs"));
  }
  if (r.optional(j, "critical_steps")) {
    s.critical_steps = r.count(r.field(j, loc, "critical_steps"));
  }
  if (r.optional(j, "bifurcations")) s.bifurcations = r.count(r.field(j, loc, "bifurcations"));
  s.solve_seconds = r.non_negative(r.field(j, loc, "solve_seconds"), "a time");
  return s;
}

// "sliding": one entry per guide and ring of the cable, in its order (absent in files from before
// sliding attachments, which have none).
void read_sliding(const Reader& r, const json& j, const Loc& loc, const ResultsCable& cable,
                  CableStepResult& c) {
  std::vector<const ResultsAttachment*> sliding;
  for (const ResultsAttachment& a : cable.attachments) {
    if (is_sliding(a.kind)) sliding.push_back(&a);
  }
  if (sliding.empty() && !r.optional(j, "sliding")) return;
  const Field list = r.field(j, loc, "sliding");
  r.array(list.value, list.loc, sliding.size(),
          fmt::format("one per guide and ring of cable '{}'", cable.name));
  for (size_t i = 0; i < sliding.size(); ++i) {
    const json& x = list.value[i];
    const Loc at = list.loc[i];
    r.object(x, at);
    SlidingResult slide;
    const Field name = r.field(x, at, "attachment");
    slide.attachment = r.text(name);
    if (slide.attachment != sliding[i]->name) {
      r.fail(name.loc, fmt::format("expected \"{}\" (the cable's guides and rings in order), "
                                   "found {}",
                                   sliding[i]->name, found(name.value)));
    }
    slide.s_m =
        r.number(r.field(x, at, "s"), 0.0, cable.length_m, "an arc length within the cable");
    slide.slip_m = r.number(r.field(x, at, "slip"));
    slide.normal_force_N = r.non_negative(r.field(x, at, "normal_force"), "a force");
    slide.stop_force_N = r.non_negative(r.field(x, at, "stop_force"), "a force");
    slide.stop = r.integer(r.field(x, at, "stop"), -1, 1);
    if (sliding[i]->kind == AttachmentKind::kRetraction) {
      slide.retraction = true;
      slide.stroke_m = r.number(r.field(x, at, "stroke"));
      slide.pull_N = r.number(r.field(x, at, "pull"));
    }
    c.sliding.push_back(std::move(slide));
  }
}

CableStepResult cable_step(const Reader& r, const json& j, const Loc& loc,
                           const ResultsCable& cable) {
  r.object(j, loc);
  CableStepResult c;
  const size_t nodes = static_cast<size_t>(cable.elements) + 1;
  const std::string per_node = fmt::format("one per node of cable '{}': elements + 1", cable.name);
  const Field p = r.field(j, loc, "nodes");
  r.array(p.value, p.loc, nodes, per_node);
  c.nodes_W.reserve(nodes);
  for (size_t i = 0; i < nodes; ++i) c.nodes_W.push_back(r.vec3(p.value[i], p.loc[i]));
  const Field t = r.field(j, loc, "tangents");
  r.array(t.value, t.loc, nodes, per_node);
  c.tangents_W.reserve(nodes);
  for (size_t i = 0; i < nodes; ++i) c.tangents_W.push_back(r.vec3(t.value[i], t.loc[i]));

  const Field reactions = r.field(j, loc, "reactions");
  r.array(reactions.value, reactions.loc, cable.attachments.size(),
          fmt::format("one per attachment of cable '{}'", cable.name));
  for (size_t i = 0; i < cable.attachments.size(); ++i) {
    const json& x = reactions.value[i];
    const Loc at = reactions.loc[i];
    r.object(x, at);
    ReactionResult reaction;
    const Field name = r.field(x, at, "attachment");
    reaction.attachment = r.text(name);
    if (reaction.attachment != cable.attachments[i].name) {
      r.fail(name.loc, fmt::format("expected \"{}\" (the cable's attachments in order), found {}",
                                   cable.attachments[i].name, found(name.value)));
    }
    reaction.force_N = r.vec3(r.field(x, at, "force"));
    reaction.moment_Nm = r.vec3(r.field(x, at, "moment"));
    if (r.optional(x, "torque")) reaction.torque_Nm = r.number(r.field(x, at, "torque"));
    c.reactions.push_back(std::move(reaction));
  }
  read_sliding(r, j, loc, cable, c);

  const Field contact = r.field(j, loc, "contact");
  r.array(contact.value, contact.loc);
  const size_t most = static_cast<size_t>(cable.elements) * kMaxResultsGaussPoints;
  if (contact.value.size() > most) {
    r.fail(contact.loc, fmt::format("{} contact points, more than {} elements can have ({} each)",
                                    contact.value.size(), cable.elements, kMaxResultsGaussPoints));
  }
  const double slack = 1e-9 * cable.length_m;
  for (size_t i = 0; i < contact.value.size(); ++i) {
    const json& x = contact.value[i];
    const Loc at = contact.loc[i];
    r.object(x, at);
    ContactResult k;
    k.element = r.integer(r.field(x, at, "element"), 0, cable.elements - 1);
    k.gauss_point = r.integer(r.field(x, at, "gauss_point"), 0, kMaxResultsGaussPoints - 1);
    const Field s = r.field(x, at, "s");
    k.s_m = r.number(s);
    const double s0 = cable.node_s_m[static_cast<size_t>(k.element)];
    const double s1 = cable.node_s_m[static_cast<size_t>(k.element) + 1];
    if (k.s_m < s0 - slack || k.s_m > s1 + slack) {
      r.fail(s.loc,
             fmt::format("{} m is outside its element {} ({} to {} m)", k.s_m, k.element, s0, s1));
    }
    k.gap_m = r.number(r.field(x, at, "gap"));
    k.line_force_N_m = r.non_negative(r.field(x, at, "line_force"), "a line force");
    k.weight_m = r.non_negative(r.field(x, at, "weight"), "a weight");
    k.body = r.name(r.field(x, at, "body"));
    k.point_W = r.vec3(r.field(x, at, "point"));
    k.normal_W = r.vec3(r.field(x, at, "normal"));
    c.contact.push_back(std::move(k));
  }

  const size_t samples = static_cast<size_t>(kSectionSamplesPerElement) * cable.elements + 1;
  const Field sections = r.field(j, loc, "sections");
  r.array(sections.value, sections.loc, samples,
          fmt::format("{} per element of cable '{}' + 1", kSectionSamplesPerElement, cable.name));
  c.sections.reserve(samples);
  for (size_t i = 0; i < samples; ++i) {
    const json& x = sections.value[i];
    const Loc at = sections.loc[i];
    r.object(x, at);
    SectionSample q;
    q.s_m = r.number(r.field(x, at, "s"));
    q.axial_strain = r.number(r.field(x, at, "axial_strain"));
    q.curvature_1_m = r.non_negative(r.field(x, at, "curvature"), "a curvature");
    q.axial_force_N = r.number(r.field(x, at, "axial_force"));
    q.bending_moment_Nm = r.number(r.field(x, at, "bending_moment"));
    q.bend_radius_m = r.radius_or_null(r.field(x, at, "bend_radius"));
    q.stress_axial_Pa = r.number(r.field(x, at, "stress_axial"));
    q.stress_bending_Pa = r.number(r.field(x, at, "stress_bending"));
    // The torsion keys are absent in files from before the rod with torsion: 0, no twist.
    for (const auto& [key, value] :
         {std::pair{"twist_angle", &q.twist_angle_rad},
          std::pair{"twist_rate", &q.twist_rate_radpm}, std::pair{"torque", &q.torque_Nm}}) {
      if (r.optional(x, key)) *value = r.number(r.field(x, at, key));
    }
    if (r.optional(x, "stress_shear")) {
      q.stress_shear_Pa = r.non_negative(r.field(x, at, "stress_shear"), "a shear stress");
    }
    q.stress_max_Pa = r.number(r.field(x, at, "stress_max"));
    c.sections.push_back(q);
  }
  // Added with the augmented Lagrangian: absent in files from before.
  if (r.optional(j, "clearance")) {
    const Field clearance = r.field(j, loc, "clearance");
    r.array(clearance.value, clearance.loc);
    for (size_t i = 0; i < clearance.value.size(); ++i) {
      const json& x = clearance.value[i];
      const Loc at = clearance.loc[i];
      r.object(x, at);
      BodyClearance k;
      k.body = r.name(r.field(x, at, "body"));
      const Field value = r.field(x, at, "clearance");
      // null: no element takes part in contact (+infinity)
      k.clearance_m =
          value.value.is_null() ? std::numeric_limits<double>::infinity() : r.number(value);
      k.s_m = r.number(r.field(x, at, "s"));
      c.clearance.push_back(std::move(k));
    }
  }
  c.iterations = r.count(r.field(j, loc, "iterations"));
  c.cutbacks = r.count(r.field(j, loc, "cutbacks"));
  if (r.optional(j, "augmentations")) c.augmentations = r.count(r.field(j, loc, "augmentations"));
  if (r.optional(j, "snap_throughs")) c.snap_throughs = r.count(r.field(j, loc, "snap_throughs"));
  c.negative_eigenvalues = r.integer(r.field(j, loc, "negative_eigenvalues"), -1, kIntMax);
  // Added with path following: 0 in files from before.
  if (r.optional(j, "indefinite_iterations")) {
    c.indefinite_iterations = r.count(r.field(j, loc, "indefinite_iterations"));
  }
  if (r.optional(j, "followed_paths"))
    c.followed_paths = r.count(r.field(j, loc, "followed_paths"));
  if (r.optional(j, "bifurcations")) c.bifurcations = r.count(r.field(j, loc, "bifurcations"));
  if (c.bifurcations > 0) {
    const Field f = r.field(j, loc, "bifurcation");
    r.array(f.value, f.loc, 2, "from, to");
    c.bifurcation_from = r.number(f.value[0], f.loc[size_t{0}]);
    c.bifurcation_to = r.number(f.value[1], f.loc[size_t{1}]);
  }
  return c;
}

Phase phase(const Reader& r, const Field& f) {
  const std::string name = r.text(f);
  if (name == "weight") return Phase::kWeight;
  if (name == "init") return Phase::kInit;
  if (name == "motion") return Phase::kMotion;
  r.fail(f.loc, "expected \"weight\", \"init\" or \"motion\", found " + found(f.value));
}

// Checks step k (its index, phase and time against the steps before it) and reads it.
// The step's "cable_clearance" entries (absent in files from before it, and in steps without an
// entry): cables named in "cables", a pair in job order (a before b, or a cable with itself), its
// arc lengths within each cable, pairs in increasing order.
std::vector<CableClearance> read_cable_clearances(const Reader& r, const json& j, const Loc& loc,
                                                  const std::vector<ResultsCable>& cables) {
  r.array(j, loc);
  std::vector<CableClearance> out;
  std::pair<int, int> previous{-1, -1};
  for (size_t i = 0; i < j.size(); ++i) {
    const json& x = j[i];
    const Loc at = loc[i];
    r.object(x, at);
    CableClearance c;
    const auto cable = [&](const char* key, std::string& name) {
      const Field f = r.field(x, at, key);
      name = r.text(f);
      for (size_t k = 0; k < cables.size(); ++k) {
        if (cables[k].name == name) return static_cast<int>(k);
      }
      r.fail(f.loc, "names no cable in \"cables\": " + found(f.value));
    };
    const int a = cable("cable_a", c.cable_a);
    const int b = cable("cable_b", c.cable_b);
    if (!(std::pair{a, b} > previous) || b < a) {
      r.fail(at, fmt::format("cables '{}' and '{}' out of order: pairs run in job order, each "
                             "once (a before b, or a cable with itself)",
                             c.cable_a, c.cable_b));
    }
    previous = {a, b};
    c.clearance_m = r.number(r.field(x, at, "clearance"));
    const auto arc = [&](const char* key, const ResultsCable& on) {
      return r.number(
          r.field(x, at, key), 0.0, on.length_m,
          fmt::format("an arc length from 0 to {} (cable '{}')", on.length_m, on.name).c_str());
    };
    c.s_a_m = arc("s_a", cables[a]);
    c.s_b_m = arc("s_b", cables[b]);
    out.push_back(std::move(c));
  }
  return out;
}

StepResult step(const Reader& r, const json& j, const Loc& loc, size_t k,
                const std::vector<ResultsCable>& cables, const StepResult* previous,
                std::optional<double> previous_motion_time_s) {
  r.object(j, loc);
  StepResult s;
  s.index = r.count(r.field(j, loc, "index"));
  if (static_cast<size_t>(s.index) != k) {
    r.fail(loc["index"], fmt::format("expected {} (steps are numbered 0, 1, 2, ... in order), "
                                     "found {}",
                                     k, s.index));
  }
  const Field phase_field = r.field(j, loc, "phase");
  s.phase = phase(r, phase_field);
  if (previous != nullptr && phase_rank(s.phase) < phase_rank(previous->phase)) {
    r.fail(phase_field.loc, fmt::format("\"{}\" after \"{}\": the phases run weight, init, motion",
                                        phase_name(s.phase), phase_name(previous->phase)));
  }
  const Field time = r.field(j, loc, "time");
  s.time_s = r.number(time);
  if (s.phase == Phase::kMotion && previous_motion_time_s &&
      !(s.time_s > *previous_motion_time_s)) {
    r.fail(time.loc, fmt::format("{} s is not after the previous motion step's {} s", s.time_s,
                                 *previous_motion_time_s));
  }
  // Motion steps hold 1; files of earlier versions hold the step's time there (not used).
  s.phase_progress = 1.0;
  if (r.optional(j, "progress")) {
    const Field progress = r.field(j, loc, "progress");
    if (s.phase == Phase::kMotion) {
      r.number(progress);
    } else {
      s.phase_progress = r.number(progress, 0.0, 1.0, "a fraction 0 to 1");
    }
  }
  const Field joints = r.field(j, loc, "joints");
  if (previous == nullptr) {
    r.array(joints.value, joints.loc);
  } else {
    r.array(joints.value, joints.loc, previous->joints.size(), "as many as the step before");
  }
  s.joints.reserve(joints.value.size());
  for (size_t i = 0; i < joints.value.size(); ++i) {
    s.joints.push_back(r.number(joints.value[i], joints.loc[i]));
  }
  s.iterations = r.count(r.field(j, loc, "iterations"));
  s.cutbacks = r.count(r.field(j, loc, "cutbacks"));
  if (r.optional(j, "augmentations")) s.augmentations = r.count(r.field(j, loc, "augmentations"));
  if (r.optional(j, "snap_throughs")) s.snap_throughs = r.count(r.field(j, loc, "snap_throughs"));
  const Field c = r.field(j, loc, "cables");
  r.array(c.value, c.loc, cables.size(), "one per cable in \"cables\"");
  s.cables.reserve(cables.size());
  for (size_t i = 0; i < cables.size(); ++i) {
    s.cables.push_back(cable_step(r, c.value[i], c.loc[i], cables[i]));
  }
  if (const json* clearance = r.optional(j, "cable_clearance")) {
    s.cable_clearances = read_cable_clearances(r, *clearance, loc["cable_clearance"], cables);
  }
  return s;
}

std::vector<EmbeddedAttachment> embedded(const Reader& r, const json& j, const Loc& loc,
                                         const std::vector<ResultsCable>& cables) {
  r.array(j, loc);
  std::vector<EmbeddedAttachment> out;
  for (size_t i = 0; i < j.size(); ++i) {
    const json& x = j[i];
    const Loc at = loc[i];
    r.object(x, at);
    EmbeddedAttachment e;
    const Field cable = r.field(x, at, "cable");
    e.cable = r.text(cable);
    const ResultsCable* record = nullptr;
    for (const ResultsCable& c : cables) {
      if (c.name == e.cable) record = &c;
    }
    if (record == nullptr) r.fail(cable.loc, "names no cable in \"cables\": " + found(cable.value));
    const Field attachment = r.field(x, at, "attachment");
    e.attachment = r.text(attachment);
    bool known = false;
    for (const ResultsAttachment& a : record->attachments) known = known || a.name == e.attachment;
    if (!known) {
      r.fail(attachment.loc, fmt::format("names no attachment of cable '{}': {}", e.cable,
                                         found(attachment.value)));
    }
    e.body = r.name(r.field(x, at, "body"));
    e.clearance_m = r.number(r.field(x, at, "clearance"));
    e.time_s = r.number(r.field(x, at, "time"));
    out.push_back(std::move(e));
  }
  return out;
}

RecordedPose pose(const Reader& r, const json& j, const Loc& loc) {
  r.array(j, loc, 7, "a unit quaternion w, x, y, z and a position x, y, z");
  RecordedPose p;
  for (size_t i = 0; i < 4; ++i) p.q_wxyz[static_cast<int>(i)] = r.number(j[i], loc[i]);
  for (size_t i = 0; i < 3; ++i) p.p_W[static_cast<int>(i)] = r.number(j[4 + i], loc[4 + i]);
  const double norm = p.q_wxyz.norm();
  if (!(std::abs(norm - 1.0) <= 1e-9)) {
    r.fail(loc, fmt::format("the quaternion's length is {}, not 1", norm));
  }
  return p;
}

std::optional<double> optional_number(const Reader& r, const json& j, const Loc& loc,
                                      std::string_view key) {
  const Field f = r.field(j, loc, key);
  if (f.value.is_null()) return std::nullopt;
  return r.number(f);
}

void cable_v2(const Reader& r, const json& j, const Loc& loc, ResultsCable& c) {
  const Field model = r.field(j, loc, "model");
  const std::string name = r.text(model);
  if (name == "torsion") {
    c.model = CableModelKind::kTorsion;
  } else if (name == "torsion_free") {
    c.model = CableModelKind::kTorsionFree;
  } else {
    r.fail(model.loc, "expected \"torsion\" or \"torsion_free\", found " + found(model.value));
  }
  const Field limits = r.field(j, loc, "limits");
  r.object(limits.value, limits.loc);
  LimitsSpec& l = c.limits;
  const json& v = limits.value;
  const Loc& at = limits.loc;
  l.min_bend_radius_m = optional_number(r, v, at, "min_bend_radius");
  l.max_stress_Pa = optional_number(r, v, at, "max_stress");
  l.max_strain = optional_number(r, v, at, "max_strain");
  l.max_contact_force_N_m = optional_number(r, v, at, "max_contact_force");
  l.max_clamp_force_N = optional_number(r, v, at, "max_clamp_force");
  l.max_tautness = optional_number(r, v, at, "max_tautness");
  l.max_twist_rate_radpm = optional_number(r, v, at, "max_twist_rate");
  l.max_torque_Nm = optional_number(r, v, at, "max_torque");
  l.min_clearance_m = optional_number(r, v, at, "min_clearance");
  l.max_body_force_N = optional_number(r, v, at, "max_body_force");
  // Absent in files from before cable-cable clearance: not checked.
  if (r.optional(v, "min_cable_clearance")) {
    l.min_cable_clearance_m = optional_number(r, v, at, "min_cable_clearance");
  }
  if (r.optional(v, "max_slip")) l.max_slip_m = optional_number(r, v, at, "max_slip");
}

RenderSpec render_settings(const Reader& r, const json& j, const Loc& loc) {
  r.object(j, loc);
  RenderSpec s;
  // The job format's bounds (job/parse_settings.cc): a frame buffer is sized from these.
  s.width = r.integer(r.field(j, loc, "width"), 16, 8192);
  s.height = r.integer(r.field(j, loc, "height"), 16, 8192);
  s.every = r.integer(r.field(j, loc, "every"), 1, kIntMax);
  s.supersample = r.integer(r.field(j, loc, "supersample"), 1, 4);
  const Field field = r.field(j, loc, "field");
  const std::string f = r.text(field);
  bool known = false;
  for (ColourField c :
       {ColourField::kStress, ColourField::kBendUtilisation, ColourField::kAxialStrain,
        ColourField::kContactForce, ColourField::kTwist}) {
    if (f == colour_field_name(c)) {
      s.field = c;
      known = true;
    }
  }
  if (!known)
    r.fail(field.loc,
           "expected a colour field (stress, bend_utilisation, axial_strain, "
           "contact_force or twist), found " +
               found(field.value));
  s.show_frames = r.boolean(r.field(j, loc, "show_frames"));
  s.vtk = r.boolean(r.field(j, loc, "vtk"));
  // Absent in files from before the viewer: true, the default.
  if (r.optional(j, "viewer")) s.viewer = r.boolean(r.field(j, loc, "viewer"));
  // Files written before the key: opaque links.
  if (r.optional(j, "translucent_links")) {
    s.translucent_links = r.boolean(r.field(j, loc, "translucent_links"));
  }
  const Field cameras = r.field(j, loc, "cameras");
  r.array(cameras.value, cameras.loc);
  for (size_t i = 0; i < cameras.value.size(); ++i) {
    const json& c = cameras.value[i];
    const Loc at = cameras.loc[i];
    r.object(c, at);
    CameraSpec camera;
    camera.view = r.name(r.field(c, at, "view"));
    camera.up_W = r.vec3(r.field(c, at, "up"));
    camera.fov_deg =
        r.number(r.field(c, at, "fov"), 0.1, 170.0, "an angle from 0.1 to 170 degrees");
    if (r.optional(c, "eye")) camera.eye_W = r.vec3(r.field(c, at, "eye"));
    if (r.optional(c, "target")) camera.target_W = r.vec3(r.field(c, at, "target"));
    s.cameras.push_back(std::move(camera));
  }
  return s;
}

WorldShape world_shape(const Reader& r, const Field& f) {
  const std::string name = r.text(f);
  for (WorldShape shape : {WorldShape::kPlane, WorldShape::kSphere, WorldShape::kCylinder,
                           WorldShape::kCapsule, WorldShape::kBox, WorldShape::kMesh}) {
    if (name == world_shape_name(shape)) return shape;
  }
  r.fail(f.loc, "expected plane, sphere, cylinder, capsule, box or mesh, found " + found(f.value));
}

// A mesh file of the output directory: a plain relative path below it (never outside it).
fs::path mesh_file(const Reader& r, const Field& f, const fs::path& dir) {
  const std::string name = r.name(f);
  const fs::path relative(name);
  bool inside = relative.is_relative() && !relative.has_root_name();
  for (const fs::path& part : relative) inside = inside && part != ".." && part != ".";
  if (!inside) {
    r.fail(f.loc, "expected a path inside the output directory (relative, without ..), found " +
                      found(f.value));
  }
  return dir / relative;
}

WorldRecord world_record(const Reader& r, const json& j, const Loc& loc, const fs::path& dir) {
  r.object(j, loc);
  WorldRecord world;
  const Field meshes = r.field(j, loc, "meshes");
  r.array(meshes.value, meshes.loc);
  for (size_t i = 0; i < meshes.value.size(); ++i) {
    const json& m = meshes.value[i];
    const Loc at = meshes.loc[i];
    r.object(m, at);
    WorldMesh mesh;
    const Field file = r.field(m, at, "file");
    mesh.file = r.name(file);
    const fs::path path = mesh_file(r, file, dir);
    const int vertices = r.count(r.field(m, at, "vertices"));
    const int triangles = r.count(r.field(m, at, "triangles"));
    try {
      mesh.mesh = std::make_shared<const IndexedMesh>(read_stl(path));
    } catch (const std::exception& e) {
      r.fail(file.loc, std::string("the mesh cannot be read: ") + e.what());
    }
    if (mesh.mesh->vertices.size() != static_cast<size_t>(vertices) ||
        mesh.mesh->triangles.size() != static_cast<size_t>(triangles)) {
      r.fail(at,
             fmt::format("{} holds {} vertices and {} triangles, the results say {} and {} (was "
                         "it replaced after the run?)",
                         path.string(), mesh.mesh->vertices.size(), mesh.mesh->triangles.size(),
                         vertices, triangles));
    }
    world.meshes.push_back(std::move(mesh));
  }
  const Field links = r.field(j, loc, "links");
  r.array(links.value, links.loc);
  for (size_t i = 0; i < links.value.size(); ++i) {
    world.link_names.push_back(r.name(Field{links.value[i], links.loc[i]}));
  }
  const Field bodies = r.field(j, loc, "bodies");
  r.array(bodies.value, bodies.loc);
  for (size_t i = 0; i < bodies.value.size(); ++i) {
    const json& b = bodies.value[i];
    const Loc at = bodies.loc[i];
    r.object(b, at);
    WorldBody body;
    body.name = r.name(r.field(b, at, "name"));
    body.shape = world_shape(r, r.field(b, at, "shape"));
    switch (body.shape) {
      case WorldShape::kSphere:
        body.radius_m = r.positive(r.field(b, at, "radius"), "a radius");
        break;
      case WorldShape::kCylinder:
      case WorldShape::kCapsule:
        body.radius_m = r.positive(r.field(b, at, "radius"), "a radius");
        body.length_m = r.non_negative(r.field(b, at, "length"), "a length");
        break;
      case WorldShape::kBox: {
        const Field h = r.field(b, at, "half_extents");
        body.half_extents_m = r.vec3(h);
        if (!(body.half_extents_m.minCoeff() > 0.0)) r.fail(h.loc, "expected half extents > 0");
        break;
      }
      case WorldShape::kMesh:
        body.mesh = r.integer(r.field(b, at, "mesh"), 0,
                              static_cast<std::int64_t>(world.meshes.size()) - 1);
        break;
      case WorldShape::kPlane:
        break;
    }
    const Field colour = r.field(b, at, "colour");
    r.array(colour.value, colour.loc, 3, "red, green, blue");
    for (size_t c = 0; c < 3; ++c) {
      body.colour[c] = static_cast<float>(
          r.number(Field{colour.value[c], colour.loc[c]}, 0.0, 1.0, "a colour component 0 to 1"));
    }
    body.link = r.integer(r.field(b, at, "link"), kWorldLink,
                          static_cast<std::int64_t>(world.link_names.size()) - 1);
    if (r.optional(b, "moving")) {
      const Field moving = r.field(b, at, "moving");
      body.moving = r.integer(moving, world.moving_bodies, world.moving_bodies);
      ++world.moving_bodies;
    } else {
      const Field p = r.field(b, at, "pose");
      body.X_WB = pose(r, p.value, p.loc);
    }
    world.bodies.push_back(std::move(body));
  }
  return world;
}

void step_poses(const Reader& r, const json& j, const Loc& loc, const WorldRecord& world,
                StepResult& s) {
  const Field bodies = r.field(j, loc, "bodies");
  r.array(bodies.value, bodies.loc, static_cast<size_t>(world.moving_bodies),
          "one per moving body of \"world\"");
  for (size_t i = 0; i < bodies.value.size(); ++i) {
    s.body_poses.push_back(pose(r, bodies.value[i], bodies.loc[i]));
  }
  const Field links = r.field(j, loc, "links");
  r.array(links.value, links.loc, world.link_names.size(), "one per link of \"world\"");
  for (size_t i = 0; i < links.value.size(); ++i) {
    s.link_poses.push_back(pose(r, links.value[i], links.loc[i]));
  }
}

// Checks the schema name; a later version of the format is told apart from another file.
int check_schema(const Reader& r, const Field& f) {
  const std::string schema = r.text(f);
  if (schema == kResultsSchema) return 2;
  if (schema == kResultsSchemaV1) return 1;
  const std::string_view family = "wiresim.results/";
  if (schema.starts_with(family)) {
    r.fail(f.loc, fmt::format("version {} of the results format is not supported: this wiresim "
                              "reads {} and {}",
                              schema.substr(family.size()), kResultsSchemaV1, kResultsSchema));
  }
  r.fail(f.loc, fmt::format("expected \"{}\", found {}: not a wiresim results file", kResultsSchema,
                            found(f.value)));
}

// Where a parse failed: nlohmann's DOM parser reports a byte offset for syntax errors only, its
// SAX interface reports one for every error (a number out of range too).
class ErrorOffset : public nlohmann::json_sax<json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception&) override {
    offset = position;
    return false;
  }
  std::size_t offset = 0;
};

// nlohmann's message without its "[json.exception.parse_error.101] parse error at ...: " prefix.
std::string parse_message(const std::string& what) {
  std::string message = what;
  if (const size_t end = message.find("] "); message.starts_with("[") && end != std::string::npos) {
    message = message.substr(end + 2);
  }
  if (message.starts_with("parse error")) {
    if (const size_t colon = message.find(": "); colon != std::string::npos) {
      message = message.substr(colon + 2);
    }
  }
  return message;
}

[[noreturn]] void fail_parse(const fs::path& path, const std::string& text,
                             const json::exception& e) {
  ErrorOffset sax;
  json::sax_parse(text, &sax);
  // The offset counts the characters read, the offending one (or the end) included.
  const size_t last = std::min(sax.offset > 0 ? sax.offset - 1 : 0, text.size());
  int line = 1;
  size_t line_start = 0;  // of the offending character's line
  for (size_t i = 0; i < last; ++i) {
    if (text[i] != '\n') continue;
    ++line;
    line_start = i + 1;
  }
  const size_t column = last - line_start + 1;
  throw ResultsError(path, line, static_cast<int>(column),
                     "not valid JSON: " + parse_message(e.what()));
}

}  // namespace

ResultsError::ResultsError(fs::path file, std::string location, std::string problem)
    : std::runtime_error(file.string() + ": " + (location.empty() ? "" : location + ": ") +
                         problem),
      file_(std::move(file)),
      location_(std::move(location)),
      problem_(std::move(problem)) {}

ResultsError::ResultsError(fs::path file, int line, int column, std::string problem)
    : std::runtime_error(fmt::format("{}:{}:{}: {}", file.string(), line, column, problem)),
      file_(std::move(file)),
      problem_(std::move(problem)),
      line_(line),
      column_(column) {}

ResultsFile read_results(const fs::path& path) {
  std::error_code error;
  const std::uintmax_t bytes = fs::file_size(path, error);
  if (error) throw ResultsError(path, "", "cannot be read: " + error.message());
  if (bytes > kMaxResultsFileBytes) {
    throw ResultsError(path, "",
                       fmt::format("{} bytes, more than the {} a results file may have", bytes,
                                   kMaxResultsFileBytes));
  }
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ResultsError(path, "", "cannot be read");
    text.resize(static_cast<size_t>(bytes));
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.gcount() != static_cast<std::streamsize>(text.size())) {
      throw ResultsError(path, "", "cannot be read (it changed while being read)");
    }
  }
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    fail_parse(path, text, e);
  }
  text = {};

  const Reader r(path);
  const Loc root;
  r.object(doc, root);
  ResultsFile out;
  out.path = path;
  out.version = check_schema(r, r.field(doc, root, "schema"));
  const Field job = r.field(doc, root, "job");
  r.object(job.value, job.loc);
  out.job_name = r.text(r.field(job.value, job.loc, "name"));
  out.job_path = r.text(r.field(job.value, job.loc, "path"));
  const Field unit = r.field(job.value, job.loc, "angle_unit");
  const std::string angle_unit = r.text(unit);
  if (angle_unit != "deg" && angle_unit != "rad") {
    r.fail(unit.loc, "expected \"deg\" or \"rad\", found " + found(unit.value));
  }
  out.angles_in_degrees = angle_unit == "deg";
  const Field summary_field = r.field(doc, root, "summary");
  out.run.summary = summary(r, summary_field.value, summary_field.loc);

  const Field cables = r.field(doc, root, "cables");
  r.array(cables.value, cables.loc);
  if (cables.value.empty()) r.fail(cables.loc, "expected at least one cable");
  for (size_t i = 0; i < cables.value.size(); ++i) {
    ResultsCable c = cable_record(r, cables.value[i], cables.loc[i]);
    if (out.version >= 2) cable_v2(r, cables.value[i], cables.loc[i], c);
    for (const ResultsCable& other : out.cables) {
      if (other.name == c.name) {
        r.fail(cables.loc[i]["name"], fmt::format("\"{}\" names two cables", c.name));
      }
    }
    out.cables.push_back(std::move(c));
  }
  if (out.version >= 2) {
    const Field render = r.field(doc, root, "render");
    out.render = render_settings(r, render.value, render.loc);
    const Field world = r.field(doc, root, "world");
    out.run.world = world_record(r, world.value, world.loc, path.parent_path());
  }
  if (const json* e = r.optional(doc, "embedded_attachments")) {
    out.run.embedded_attachments = embedded(r, *e, root["embedded_attachments"], out.cables);
  }

  const Field steps = r.field(doc, root, "steps");
  r.array(steps.value, steps.loc);
  out.run.steps.reserve(steps.value.size());
  int motion_steps = 0;
  std::optional<double> previous_motion_time_s;
  for (size_t k = 0; k < steps.value.size(); ++k) {
    const StepResult* previous = k > 0 ? &out.run.steps.back() : nullptr;
    StepResult s =
        step(r, steps.value[k], steps.loc[k], k, out.cables, previous, previous_motion_time_s);
    if (out.version >= 2) step_poses(r, steps.value[k], steps.loc[k], out.run.world, s);
    if (s.phase == Phase::kMotion) {
      ++motion_steps;
      previous_motion_time_s = s.time_s;
    }
    out.run.steps.push_back(std::move(s));
  }
  // The summary counts what the steps hold (the t0 state is not a motion step of its own).
  const Loc at_summary = summary_field.loc;
  if (static_cast<size_t>(out.run.summary.steps) != out.run.steps.size()) {
    r.fail(at_summary["steps"],
           fmt::format("{}, but \"steps\" holds {}", out.run.summary.steps, out.run.steps.size()));
  }
  if (out.run.summary.motion_steps != std::max(motion_steps - 1, 0)) {
    r.fail(at_summary["motion_steps"],
           fmt::format("{}, but \"steps\" holds {} motion steps after the t0 state",
                       out.run.summary.motion_steps, std::max(motion_steps - 1, 0)));
  }
  return out;
}

}  // namespace wiresim
