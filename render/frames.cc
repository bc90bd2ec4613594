#include "render/frames.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "beam/hermite.h"
#include "job/cable_mesh.h"
#include "render/annotations.h"
#include "render/camera.h"
#include "render/colormap.h"
#include "render/colour_field.h"
#include "render/framing.h"
#include "render/png_writer.h"
#include "render/renderer.h"
#include "render/video.h"
#include "render/world_parts.h"
#include "sim/step_metrics.h"

namespace wiresim::render {
namespace {

MarkerShape marker_shape(AttachmentKind kind) {
  switch (kind) {
    case AttachmentKind::kRing:
      return MarkerShape::kRing;
    case AttachmentKind::kGuide:
      return MarkerShape::kGuide;
    case AttachmentKind::kRetraction:
      return MarkerShape::kEntrance;
    case AttachmentKind::kClamp:
    case AttachmentKind::kPin:
    case AttachmentKind::kSwivel:
      break;
  }
  return MarkerShape::kCollar;
}

// The cable's unit tangent at arc length s_m, linear between the nodes' tangents: enough to
// orient a marker, which is drawn larger than the cable.
Eigen::Vector3d cable_direction(const std::vector<double>& node_s, const CableStepResult& cable,
                                double s_m) {
  const size_t last = std::min(node_s.size(), cable.tangents_W.size()) - 1;
  size_t i = 0;
  while (i + 1 < last && node_s[i + 1] < s_m) ++i;
  const double span = node_s[i + 1] - node_s[i];
  const double w = span > 0.0 ? std::clamp((s_m - node_s[i]) / span, 0.0, 1.0) : 0.0;
  const Eigen::Vector3d t_W = (1.0 - w) * cable.tangents_W[i] + w * cable.tangents_W[i + 1];
  return t_W.norm() > 0.0 ? t_W.normalized()
                          : Eigen::Vector3d(cable.nodes_W[i + 1] - cable.nodes_W[i]).normalized();
}

namespace fs = std::filesystem;

constexpr int kSamplesPerElement = 12;  // tube rings per element: the Hermite curve looks smooth

// Everything fixed over the sequence: the world's geometry, the field range, the camera bounds.
// job: the job as the results tell it (sim/results_json.h results_job), for the colour scales.
// utilisation: the field is coloured relative to each cable's limit (colour_field.h), the limit
// at 1; field_limit is +infinity without one. lo, hi: the box the standard views frame.
struct SequenceContext {
  Job job;
  const WorldRecord* world = nullptr;
  std::vector<WorldPart> parts;
  std::vector<std::vector<double>> node_s;  // per cable: its mesh
  std::vector<reports::LimitCheck> checks;
  bool utilisation = false;
  double field_max = 0.0;
  double field_limit = std::numeric_limits<double>::infinity();
  double contact_scale_N_m = 0.0;  // the contact colour's top: the limit, else the run's largest
  bool contact_limited = false;
  // The close_up view's subject: the worst point of the first failed check, else of the field
  // over the motion, followed through the motion by its arc length.
  int focus_cable = 0;
  double focus_s_m = 0.0;
  double focus_half_size_m = 0.25;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
};

// The bodies a cable touches are tinted blue (far from the links' orange and the cable's
// colours), the contact points coloured from pale to deep red by their line force.
constexpr Colour kTouchedTint{0.20f, 0.50f, 0.95f};
constexpr float kTouchedTintShare = 0.55f;
constexpr float kTranslucentOpacity = 0.35f;

Colour contact_colour(double force_N_m, double scale_N_m, bool limited) {
  if (limited && force_N_m > scale_N_m) return kOverLimitColour;
  const double t = scale_N_m > 0.0 ? std::clamp(force_N_m / scale_N_m, 0.0, 1.0) : 1.0;
  return {static_cast<float>(1.0 - 0.45 * t), static_cast<float>(0.75 * (1.0 - t)),
          static_cast<float>(0.70 * (1.0 - t))};
}

std::vector<double> raw_field(const Job& job, const CableSpec& spec,
                              const std::vector<double>& node_s, const CableStepResult& c,
                              int samples) {
  std::vector<double> field(static_cast<size_t>(samples), 0.0);
  const ColourField kind = job.render.field;
  if (kind == ColourField::kContactForce) {
    // Samples are equally spaced in each element's xi (like the section samples and the tube's
    // rings), elements possibly of different lengths.
    const int elements = static_cast<int>(node_s.size()) - 1;
    for (const ContactResult& k : c.contact) {
      const int e = std::clamp(k.element, 0, elements - 1);
      const double within = (k.s_m - node_s[e]) / (node_s[e + 1] - node_s[e]);
      const double x = (e + within) / elements;
      const int i = std::clamp(static_cast<int>(std::lround(x * (samples - 1))), 0, samples - 1);
      field[i] = std::max(field[i], k.line_force_N_m);
    }
    return field;
  }
  // Section samples are equally spaced in each element's xi: interpolate linearly between them.
  const int n = static_cast<int>(c.sections.size());
  const FieldScale scale = field_scale(job, spec);
  for (int i = 0; i < samples; ++i) {
    const double x = double(i) / (samples - 1) * (n - 1);
    const int k = std::min(static_cast<int>(x), n - 2);
    const double w = x - k;
    field[i] = (1.0 - w) * field_value(kind, c.sections[k], scale) +
               w * field_value(kind, c.sections[k + 1], scale);
  }
  return field;
}

// The field as drawn: relative to the cable's limit when the frames colour by utilisation.
std::vector<double> dense_field(const Job& job, const CableSpec& spec,
                                const std::vector<double>& node_s, const CableStepResult& c,
                                int samples, bool utilisation) {
  std::vector<double> field = raw_field(job, spec, node_s, c, samples);
  if (utilisation) {
    const double limit = field_limit(job, spec).value_or(1.0);
    for (double& v : field) v = std::abs(v) / limit;
  }
  return field;
}

// node_s: the cable's mesh (job/cable_mesh.h).
RenderCable tube(const Job& job, const CableSpec& spec, const std::vector<double>& node_s,
                 const CableStepResult& c, bool utilisation) {
  RenderCable cable;
  cable.radius_m = spec.radius_m;
  const int elements = static_cast<int>(c.nodes_W.size()) - 1;
  for (int e = 0; e < elements; ++e) {
    const double h = node_s[e + 1] - node_s[e];
    for (int k = 0; k < kSamplesPerElement; ++k) {
      const double xi = -1.0 + 2.0 * k / kSamplesPerElement;
      const HermiteBasis b = hermite_basis(xi, h);
      const Eigen::Vector3d* q[4] = {&c.nodes_W[e], &c.tangents_W[e], &c.nodes_W[e + 1],
                                     &c.tangents_W[e + 1]};
      Eigen::Vector3d r = Eigen::Vector3d::Zero();
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      for (int j = 0; j < 4; ++j) {
        r += b.value[j] * *q[j];
        t += b.d_ds[j] * *q[j];
      }
      cable.centreline_W.push_back(r);
      cable.tangents_W.push_back(t.normalized());
    }
  }
  cable.centreline_W.push_back(c.nodes_W.back());
  cable.tangents_W.push_back(c.tangents_W.back().normalized());
  cable.field =
      dense_field(job, spec, node_s, c, static_cast<int>(cable.centreline_W.size()), utilisation);
  return cable;
}

Scene scene_at(const StepResult& step, const SequenceContext& context) {
  const Job& job = context.job;
  Scene scene;
  place_world_parts(*context.world, context.parts, step, scene.bodies);
  const std::vector<bool> touched = touched_parts(*context.world, context.parts, step);
  for (size_t i = 0; i < scene.bodies.size(); ++i) {
    RenderBody& b = scene.bodies[i];
    if (touched[i]) {
      const float k = kTouchedTintShare;
      b.colour = {(1.0f - k) * b.colour.r + k * kTouchedTint.r,
                  (1.0f - k) * b.colour.g + k * kTouchedTint.g,
                  (1.0f - k) * b.colour.b + k * kTouchedTint.b};
    }
    if (job.render.translucent_links) b.opacity = kTranslucentOpacity;
  }
  double worst = 0.0;
  for (size_t c = 0; c < step.cables.size(); ++c) {
    const CableSpec& spec = job.cables[c];
    const CableStepResult& result = step.cables[c];
    const std::vector<double>& node_s = context.node_s[c];
    scene.cables.push_back(tube(job, spec, node_s, result, context.utilisation));
    for (double v : scene.cables.back().field) worst = std::max(worst, v);
    for (const ContactResult& k : result.contact) {
      scene.contacts.push_back({k.point_W, k.line_force_N_m, 1.2 * spec.radius_m});
      scene.contact_colours.push_back(
          contact_colour(k.line_force_N_m, context.contact_scale_N_m, context.contact_limited));
    }
    const std::vector<int> nodes = attachment_nodes(spec, node_s);
    size_t sliding = 0;  // the step's sliding records, in the cable's order of such attachments
    for (size_t a = 0; a < nodes.size() && a < spec.attachments.size(); ++a) {
      const AttachmentKind kind = spec.attachments[a].kind;
      ClampMarker marker{result.nodes_W[nodes[a]], result.tangents_W[nodes[a]].normalized(),
                         1.6 * spec.radius_m, marker_shape(kind)};
      if (is_sliding(kind) && sliding < result.sliding.size()) {
        // Where the cable passes it now: its arc length at the step, between two nodes.
        const double s_m = result.sliding[sliding].s_m;
        marker.p_W = cable_point(node_s, result, s_m);
        marker.direction_W = cable_direction(node_s, result, s_m);
      }
      if (is_sliding(kind)) ++sliding;
      scene.clamps.push_back(marker);
    }
  }
  if (job.render.show_frames) {
    for (const RecordedPose& X_WL : step.link_poses)
      scene.frames.push_back({X_WL.isometry(), 0.15});
  }
  scene.ground.visible = true;
  scene.ground.height_m = context.lo.z() < 0.0 ? context.lo.z() : 0.0;
  scene.ground.centre_W = 0.5 * (context.lo + context.hi).head<2>();
  scene.ground.half_size_m = 0.6 * (context.hi - context.lo).head<2>().maxCoeff() + 0.5;
  scene.ground.spacing_m = 0.25;
  Overlay& o = scene.overlay;
  o.lines.push_back(job.name);
  o.lines.push_back(
      fmt::format("step {}  {}  t = {:.3f} s", step.index, phase_name(step.phase), step.time_s));
  if (!step.joints.empty()) {
    std::string joints = "q =";
    for (double q : step.joints) joints += fmt::format(" {:.1f}", q);
    o.lines.push_back(joints + (job.angles_in_degrees ? " deg" : " rad"));
  }
  const std::string label = context.utilisation ? utilisation_label(job) : field_label(job);
  o.lines.push_back(fmt::format("worst in frame: {:.3g} ({})", worst, label));
  o.colour_bar_label = label;
  o.field_min = 0.0;
  o.field_max = context.field_max;
  o.field_limit = context.field_limit;
  scene.callouts = step_callouts(job, context.checks, context.node_s, step);
  return scene;
}

// The context of results, whose steps fit their cable records and world (checked before).
SequenceContext sequence_context(const ResultsFile& results) {
  SequenceContext context;
  context.job = results_job(results);
  const Job& job = context.job;
  context.world = &results.run.world;
  context.parts = world_parts(results.run.world);
  for (const ResultsCable& cable : results.cables) context.node_s.push_back(cable.node_s_m);
  context.checks = result_checks(results, job);
  context.utilisation = colours_by_utilisation(job);
  double largest_contact_N_m = 0.0;
  for (const StepResult& step : results.run.steps) {
    if (step.phase != Phase::kMotion) continue;
    for (size_t c = 0; c < step.cables.size(); ++c) {
      for (double v : dense_field(job, job.cables[c], context.node_s[c], step.cables[c], 64,
                                  context.utilisation)) {
        context.field_max = std::max(context.field_max, v);
      }
      for (const ContactResult& k : step.cables[c].contact) {
        largest_contact_N_m = std::max(largest_contact_N_m, k.line_force_N_m);
      }
    }
  }
  if (context.utilisation) {
    // The limit sits at 1; over it is one colour, so the bar needs only a little room above.
    context.field_limit = 1.0;
    context.field_max = context.field_max > 1.0 ? 1.25 : 1.0;
  } else {
    context.field_max = field_range_max(job, context.field_max);
  }
  std::optional<double> contact_limit;
  for (const CableSpec& spec : job.cables) {
    if (spec.limits.max_contact_force_N_m) {
      contact_limit = std::min(contact_limit.value_or(*spec.limits.max_contact_force_N_m),
                               *spec.limits.max_contact_force_N_m);
    }
  }
  context.contact_limited = contact_limit.has_value();
  context.contact_scale_N_m = contact_limit.value_or(largest_contact_N_m);
  bool focused = false;
  for (const reports::LimitCheck& check : context.checks) {
    if (check.status != reports::CheckStatus::kFailed || focused) continue;
    for (size_t c = 0; c < results.cables.size(); ++c) {
      if (results.cables[c].name != check.cable) continue;
      context.focus_cable = static_cast<int>(c);
      context.focus_s_m = check.s_m;
      focused = true;
    }
  }
  if (!focused) {
    double best = -1.0;
    for (const StepResult& step : results.run.steps) {
      if (step.phase != Phase::kMotion) continue;
      const FieldWorst w = field_worst(job, context.node_s, step);
      if (w.cable < 0) continue;
      const double key = w.utilisation;
      if (key > best) {
        best = key;
        context.focus_cable = w.cable;
        context.focus_s_m = w.s_m;
      }
    }
  }
  if (!results.cables.empty()) {
    // A few dozen cable diameters: the bend, the clamp and the link beside them.
    context.focus_half_size_m =
        std::max(0.25, 12.0 * results.cables[static_cast<size_t>(context.focus_cable)].radius_m);
  }
  const Eigen::AlignedBox3d box = framing_box(results, context.parts);
  if (!box.isEmpty()) {
    context.lo = box.min();
    context.hi = box.max();
  }
  return context;
}

// The camera of a view at step (the close-up follows its subject; the others hold still).
Camera make_camera(const CameraSpec& spec, const SequenceContext& context, double aspect,
                   const StepResult& step) {
  if (spec.eye_W && spec.target_W) {
    return Camera::look_at(*spec.eye_W, *spec.target_W, spec.up_W, spec.fov_deg);
  }
  const std::optional<View> view = parse_view(spec.view);
  if (view == View::kCloseUp && !step.cables.empty()) {
    const size_t c = static_cast<size_t>(context.focus_cable);
    const Eigen::Vector3d p_W = cable_point(context.node_s[c], step.cables[c], context.focus_s_m);
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(context.focus_half_size_m);
    return Camera::fit(p_W - h, p_W + h, View::kIso, aspect, spec.fov_deg);
  }
  return Camera::fit(context.lo, context.hi, view.value_or(View::kIso), aspect, spec.fov_deg);
}

// The frames index the steps by the cable records (node_s per cable) and the world: every step
// must have one result per cable with a node and tangent per mesh node, the section samples of
// that mesh and contact points on its elements, and a pose per moving body and link.
// read_results() checks a file so; this keeps any other caller from reading past an array.
void check_results_fit(const ResultsFile& results) {
  const WorldRecord& world = results.run.world;
  for (const WorldBody& b : world.bodies) {
    if (b.shape == WorldShape::kMesh &&
        (b.mesh < 0 || static_cast<size_t>(b.mesh) >= world.meshes.size())) {
      throw std::invalid_argument("render_frames: body '" + b.name + "' names no mesh");
    }
  }
  for (const StepResult& step : results.run.steps) {
    const auto fail = [&](const std::string& what) {
      throw std::invalid_argument(fmt::format(
          "render_frames: step {}: {}: the results do not belong to this job", step.index, what));
    };
    if (step.cables.size() != results.cables.size()) {
      fail(fmt::format("{} cable(s), the job has {}", step.cables.size(), results.cables.size()));
    }
    if (step.body_poses.size() != static_cast<size_t>(world.moving_bodies) ||
        step.link_poses.size() != world.link_names.size()) {
      fail(fmt::format("{} body and {} link poses, the world has {} moving bodies and {} links",
                       step.body_poses.size(), step.link_poses.size(), world.moving_bodies,
                       world.link_names.size()));
    }
    for (size_t c = 0; c < step.cables.size(); ++c) {
      const CableStepResult& cable = step.cables[c];
      const size_t nodes = results.cables[c].node_s_m.size();
      const std::string name = results.cables[c].name;
      if (cable.nodes_W.size() != nodes || cable.tangents_W.size() != nodes) {
        fail(fmt::format("cable '{}' has {} nodes and {} tangents, its mesh {} nodes", name,
                         cable.nodes_W.size(), cable.tangents_W.size(), nodes));
      }
      const size_t samples = static_cast<size_t>(kSectionSamplesPerElement) * (nodes - 1) + 1;
      if (cable.sections.size() != samples) {
        fail(fmt::format("cable '{}' has {} section samples, its mesh {}", name,
                         cable.sections.size(), samples));
      }
      for (const ContactResult& k : cable.contact) {
        if (k.element < 0 || static_cast<size_t>(k.element) + 1 >= nodes) {
          fail(fmt::format("cable '{}' has contact on element {} of {}", name, k.element,
                           nodes - 1));
        }
      }
    }
  }
}

std::string view_of(const CameraSpec& camera) {
  return camera.eye_W ? "user" : camera.view;
}

// The first motion step and each check's worst step, one entry per step, labels joined.
std::vector<reports::KeyFrame> key_frames(const RunResult& result,
                                          const std::vector<reports::LimitCheck>& checks,
                                          const std::vector<CameraSpec>& cameras) {
  std::map<int, std::string> labels;
  for (const StepResult& step : result.steps) {
    if (step.phase != Phase::kMotion) continue;
    labels[step.index] = "first step";
    break;
  }
  const bool many_cables = std::any_of(
      checks.begin(), checks.end(), [&](const auto& c) { return c.cable != checks.front().cable; });
  for (const reports::LimitCheck& check : checks) {
    if (check.step < 0) continue;
    std::string& label = labels[check.step];
    label += fmt::format("{}worst {} ({}{})", label.empty() ? "" : ", ", check.limit,
                         reports::status_label(check.status),
                         many_cables ? ", cable " + check.cable : "");
  }
  std::vector<reports::KeyFrame> out;
  for (const auto& [step, label] : labels) {
    reports::KeyFrame k;
    k.label = label;
    k.step = step;
    for (const CameraSpec& camera : cameras) {
      k.files.push_back(fmt::format("frames/{}_{:05d}.png", view_of(camera), step));
    }
    out.push_back(std::move(k));
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::string, int>> contact_sheet_steps(const ResultsFile& results) {
  std::vector<std::pair<std::string, int>> keys;
  const Job job = results_job(results);
  const RunResult& result = results.run;
  std::vector<std::vector<double>> node_s;
  for (const ResultsCable& cable : results.cables) node_s.push_back(cable.node_s_m);
  int first = -1;
  int last = -1;
  int stress = -1;
  int radius = -1;
  int contact = -1;
  int clamp = -1;
  double max_stress_Pa = -1.0;
  double min_bend_radius_m = std::numeric_limits<double>::infinity();
  double max_contact_force_N_m = 0.0;
  double max_clamp_force_N = -1.0;
  for (size_t i = 0; i < result.steps.size(); ++i) {
    const StepResult& step = result.steps[i];
    if (step.phase != Phase::kMotion) continue;
    if (first < 0) first = static_cast<int>(i);
    last = static_cast<int>(i);
    for (size_t c = 0; c < step.cables.size() && c < job.cables.size(); ++c) {
      const CableStepMetrics m = cable_step_metrics(job.cables[c], step, step.cables[c], node_s[c]);
      const auto take = [i](double value, double& best, int& at, bool smaller) {
        if (smaller ? value < best : value > best) {
          best = value;
          at = static_cast<int>(i);
        }
      };
      take(m.max_stress_Pa.value, max_stress_Pa, stress, false);
      take(m.min_bend_radius_m.value, min_bend_radius_m, radius, true);
      take(m.max_contact_force_N_m.value, max_contact_force_N_m, contact, false);
      take(m.max_clamp_force_N.value, max_clamp_force_N, clamp, false);
    }
  }
  if (first < 0) return keys;
  // A quantity no step has (a cable straight throughout has no finite bend radius) gets no tile.
  for (const auto& [label, step] :
       {std::pair{"first step", first}, std::pair{"last step", last},
        std::pair{"max stress", stress}, std::pair{"min bend radius", radius},
        std::pair{"max contact force", contact}, std::pair{"max clamp force", clamp}}) {
    if (step >= 0) keys.emplace_back(label, step);
  }
  return keys;
}

FrameView frame_view(const ResultsFile& results, int step, const CameraSpec& camera,
                     double aspect) {
  check_results_fit(results);
  if (step < 0 || static_cast<size_t>(step) >= results.run.steps.size()) {
    throw std::invalid_argument(fmt::format("frame_view: no step {}", step));
  }
  const SequenceContext context = sequence_context(results);
  const StepResult& s = results.run.steps[static_cast<size_t>(step)];
  return {scene_at(s, context), make_camera(camera, context, aspect, s)};
}

FramesSummary render_frames(const ResultsFile& results, const fs::path& dir,
                            const FramesOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FramesSummary summary;
  const RunResult& result = results.run;
  check_results_fit(results);
  const bool any_motion =
      std::any_of(result.steps.begin(), result.steps.end(),
                  [](const StepResult& s) { return s.phase == Phase::kMotion; });
  if (!any_motion) return summary;  // a run that failed before the motion has nothing to show
  const SequenceContext context = sequence_context(results);
  const RenderSpec& spec = results.render;
  std::vector<CameraSpec> cameras = spec.cameras;
  if (cameras.empty()) cameras.push_back(CameraSpec{});
  RenderOptions render_options;
  render_options.supersample = spec.supersample;
  Renderer renderer(spec.width, spec.height, render_options);
  const double aspect = double(spec.width) / spec.height;
  fs::create_directories(dir / "frames");
  std::map<std::string, std::vector<VideoFrame>> video_frames;  // per view
  {
    PngEncoderPool pool(options.threads);
    std::vector<int> motion_steps;
    for (size_t i = 0; i < result.steps.size(); ++i) {
      if (result.steps[i].phase == Phase::kMotion) motion_steps.push_back(static_cast<int>(i));
    }
    // The worst step of every limit is drawn whatever `every` says: it is the frame to look at.
    std::set<int> worst_steps;
    for (const reports::LimitCheck& check : context.checks) {
      if (check.step >= 0) worst_steps.insert(check.step);
    }
    for (const CameraSpec& camera_spec : cameras) {
      const std::string view = view_of(camera_spec);
      for (size_t k = 0; k < motion_steps.size(); ++k) {
        const StepResult& step = result.steps[motion_steps[k]];
        const bool wanted = k % static_cast<size_t>(std::max(spec.every, 1)) == 0 ||
                            k + 1 == motion_steps.size() || worst_steps.count(step.index) > 0;
        if (!wanted) continue;
        const std::string name = fmt::format("frames/{}_{:05d}.png", view, step.index);
        const Camera camera = make_camera(camera_spec, context, aspect, step);
        pool.submit(renderer.render(scene_at(step, context), camera), (dir / name).string());
        summary.files.push_back(name);
        video_frames[view].push_back({dir / name, step.time_s});
        ++summary.frames;
      }
    }
    pool.wait();
  }

  summary.key_frames = key_frames(result, context.checks, cameras);

  // Contact sheet: the key steps at half size in a grid of 3 columns, labelled.
  const std::vector<std::pair<std::string, int>> keys = contact_sheet_steps(results);
  if (!keys.empty()) {
    const int tile_w = std::max(spec.width / 2, 16);
    const int tile_h = std::max(spec.height / 2, 16);
    const int columns = 3;
    const int rows = (static_cast<int>(keys.size()) + columns - 1) / columns;
    Image sheet;
    sheet.width = columns * tile_w;
    sheet.height = rows * tile_h;
    sheet.rgb.assign(static_cast<size_t>(sheet.width) * sheet.height * 3, 255);
    Renderer small(tile_w, tile_h, render_options);
    for (size_t i = 0; i < keys.size(); ++i) {
      const StepResult& step = result.steps[keys[i].second];
      const Camera camera = make_camera(cameras.front(), context, aspect, step);
      Scene scene = scene_at(step, context);
      scene.overlay.lines.insert(scene.overlay.lines.begin(), keys[i].first);
      scene.overlay.lines.resize(std::min<size_t>(scene.overlay.lines.size(), 3));
      const Image tile = small.render(scene, camera);
      const int x0 = static_cast<int>(i % columns) * tile_w;
      const int y0 = static_cast<int>(i / columns) * tile_h;
      for (int y = 0; y < tile_h; ++y) {
        std::copy_n(&tile.rgb[static_cast<size_t>(y) * tile_w * 3], static_cast<size_t>(tile_w) * 3,
                    &sheet.rgb[(static_cast<size_t>(y0 + y) * sheet.width + x0) * 3]);
      }
    }
    write_png(sheet, (dir / "contact_sheet.png").string());
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A real-time video per view when ffmpeg is installed (never required).
  if (video_encoder_available()) {
    for (const auto& [view, frames] : video_frames) {
      std::string error;
      if (encode_video(frames, dir / (view + ".mp4"), error)) {
        summary.files.push_back(view + ".mp4");
      } else {
        summary.warnings.push_back(view + ".mp4 not written: " + error);
      }
    }
  }
  return summary;
}

}  // namespace wiresim::render
