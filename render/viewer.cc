#include "render/viewer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "beam/hermite.h"
#include "render/gltf_writer.h"
#include "render/tessellate.h"
#include "reports/html_parts.h"
#include "reports/limit_checks.h"
#include "reports/metrics.h"
#include "sim/output_error.h"
#include "sim/step_metrics.h"

namespace wiresim::render {
namespace assets {
// render/viewer/embed.cmake, at build time.
extern const unsigned char three[];
extern const std::size_t three_size;
extern const unsigned char license[];
extern const std::size_t license_size;
extern const unsigned char page[];
extern const std::size_t page_size;
}  // namespace assets

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr int kPrimitiveSlices = 32;  // segments around a sphere, cylinder or capsule
constexpr int kLineStrip = 3;         // glTF primitive modes
constexpr int kTriangles = 4;

std::string_view asset(const unsigned char* bytes, std::size_t size) {
  return {reinterpret_cast<const char*>(bytes), size};
}

// One quantity along the cables, per section sample: the vertex attribute `attribute` of the
// cable line strips. Utilisations are value / limit (1 = at the limit).
struct Field {
  const char* key;        // the page's name for it, as render.field writes it where it can
  const char* attribute;  // glTF application-specific attribute (leading underscore)
  const char* label;
  const char* unit;
  bool utilisation;
};

constexpr Field kStress{"stress", "_STRESS", "von Mises stress", "Pa", false};
constexpr Field kBend{"bend_utilisation", "_BEND_UTILISATION", "bend utilisation", "", true};
constexpr Field kCurvature{"curvature", "_CURVATURE", "curvature", "1/m", false};
constexpr Field kStrain{"axial_strain", "_AXIAL_STRAIN", "axial strain", "", false};
constexpr Field kTwist{"twist_rate", "_TWIST_RATE", "twist rate", "rad/m", false};
constexpr Field kContact{"contact_force", "_CONTACT_FORCE", "contact line force", "N/m", false};

std::vector<Field> fields_of(const ResultsFile& results) {
  const auto any = [&](auto has) {
    return std::any_of(results.cables.begin(), results.cables.end(), has);
  };
  std::vector<Field> out{kStress};
  if (any([](const ResultsCable& c) { return c.limits.min_bend_radius_m.has_value(); })) {
    out.push_back(kBend);
  }
  out.push_back(kCurvature);
  out.push_back(kStrain);
  if (any([](const ResultsCable& c) { return c.model == CableModelKind::kTorsion; })) {
    out.push_back(kTwist);
  }
  out.push_back(kContact);
  return out;
}

const char* field_key(ColourField f) {
  switch (f) {
    case ColourField::kStress:
      return kStress.key;
    case ColourField::kBendUtilisation:
      return kBend.key;
    case ColourField::kAxialStrain:
      return kStrain.key;
    case ColourField::kContactForce:
      return kContact.key;
    case ColourField::kTwist:
      return kTwist.key;
  }
  return kStress.key;
}

double field_value(const Field& f, const LimitsSpec& limits, const SectionSample& x,
                   double line_force_N_m) {
  const std::string_view key = f.key;
  if (key == kStress.key) return x.stress_max_Pa;
  if (key == kBend.key) {
    return limits.min_bend_radius_m && std::isfinite(x.bend_radius_m)
               ? *limits.min_bend_radius_m / x.bend_radius_m
               : 0.0;
  }
  if (key == kCurvature.key) return x.curvature_1_m;
  if (key == kStrain.key) return x.axial_strain;
  if (key == kTwist.key) return x.twist_rate_radpm;
  return line_force_N_m;
}

// The cable's centre line r(s): the Hermite curve of the element holding s.
Eigen::Vector3d centre_line_W(const std::vector<double>& node_s, const CableStepResult& cable,
                              double s_m) {
  const size_t elements = node_s.size() - 1;
  size_t e = 0;
  while (e + 1 < elements && s_m > node_s[e + 1]) ++e;
  const double h = node_s[e + 1] - node_s[e];
  const double xi = std::clamp(2.0 * (s_m - node_s[e]) / h - 1.0, -1.0, 1.0);
  const HermiteBasis b = hermite_basis(xi, h);
  return b.value[0] * cable.nodes_W[e] + b.value[1] * cable.tangents_W[e] +
         b.value[2] * cable.nodes_W[e + 1] + b.value[3] * cable.tangents_W[e + 1];
}

// Each contact Gauss point's line force at its nearest section sample, the largest there (as the
// ParaView export does).
std::vector<double> sample_line_force(const std::vector<double>& node_s,
                                      const CableStepResult& cable) {
  const size_t elements = node_s.size() - 1;
  const size_t samples = kSectionSamplesPerElement * elements + 1;
  std::vector<double> out(samples, 0.0);
  for (const ContactResult& k : cable.contact) {
    const size_t e = std::min(static_cast<size_t>(std::max(k.element, 0)), elements - 1);
    const double within = (k.s_m - node_s[e]) / (node_s[e + 1] - node_s[e]);
    const long i = std::lround((static_cast<double>(e) + within) * kSectionSamplesPerElement);
    const size_t at = static_cast<size_t>(std::clamp<long>(i, 0, static_cast<long>(samples) - 1));
    out[at] = std::max(out[at], k.line_force_N_m);
  }
  return out;
}

// The body's triangles in its frame B (empty for a plane: the page draws its own floor grid).
TriMesh body_mesh(const WorldRecord& world, const WorldBody& b) {
  switch (b.shape) {
    case WorldShape::kSphere:
      return tessellate_sphere(b.radius_m, kPrimitiveSlices, kPrimitiveSlices / 2);
    case WorldShape::kCylinder:
      return tessellate_cylinder(b.radius_m, b.length_m, kPrimitiveSlices);
    case WorldShape::kCapsule:
      return tessellate_capsule(b.radius_m, b.length_m, kPrimitiveSlices, kPrimitiveSlices / 2);
    case WorldShape::kBox:
      return tessellate_box(b.half_extents_m);
    case WorldShape::kMesh: {
      // Flat shaded in the page: STL meshes carry no smooth normals.
      const IndexedMesh& m = *world.meshes.at(static_cast<size_t>(b.mesh)).mesh;
      TriMesh out;
      for (const Eigen::Vector3d& v : m.vertices) {
        out.positions.insert(
            out.positions.end(),
            {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())});
      }
      for (const Eigen::Vector3i& t : m.triangles) {
        for (int c = 0; c < 3; ++c) out.indices.push_back(static_cast<std::uint32_t>(t[c]));
      }
      return out;
    }
    case WorldShape::kPlane:
      break;
  }
  return {};
}

std::vector<float> quaternion_xyzw(const RecordedPose& X) {
  return {static_cast<float>(X.q_wxyz[1]), static_cast<float>(X.q_wxyz[2]),
          static_cast<float>(X.q_wxyz[3]), static_cast<float>(X.q_wxyz[0])};
}

std::vector<float> translation(const RecordedPose& X) {
  return {static_cast<float>(X.p_W.x()), static_cast<float>(X.p_W.y()),
          static_cast<float>(X.p_W.z())};
}

// The bodies: one glTF mesh per world mesh (shared) or primitive body, one node each under the
// root, and for the moving ones a STEP animation of rotation and translation over the steps.
void add_bodies(const ResultsFile& results, const std::vector<int>& steps, GlbBuilder& glb,
                Json& root_children) {
  const WorldRecord& world = results.run.world;
  Json& doc = glb.json();
  std::vector<int> world_mesh(world.meshes.size(), -1);
  const auto add_mesh = [&](const TriMesh& mesh, const WorldBody& b) {
    Json attributes;
    attributes["POSITION"] = glb.add_floats(mesh.positions, "VEC3", true);
    if (!mesh.normals.empty()) attributes["NORMAL"] = glb.add_floats(mesh.normals, "VEC3");
    const int indices = glb.add_indices(mesh.indices);
    doc["materials"].push_back(
        {{"name", b.name},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {b.colour[0], b.colour[1], b.colour[2], 1.0f}},
           {"metallicFactor", 0.0},
           {"roughnessFactor", 0.8}}}});
    doc["meshes"].push_back({{"name", b.name},
                             {"primitives",
                              {{{"attributes", attributes},
                                {"indices", indices},
                                {"material", doc["materials"].size() - 1},
                                {"mode", kTriangles}}}}});
    return static_cast<int>(doc["meshes"].size()) - 1;
  };
  std::vector<float> times;
  for (const int k : steps) {
    times.push_back(static_cast<float>(results.run.steps[static_cast<size_t>(k)].time_s));
  }
  Json channels = Json::array();
  Json samplers = Json::array();
  int input = -1;
  for (const WorldBody& b : world.bodies) {
    if (b.shape == WorldShape::kPlane) continue;
    int mesh = -1;
    if (b.shape == WorldShape::kMesh) {
      int& shared = world_mesh.at(static_cast<size_t>(b.mesh));
      if (shared < 0) shared = add_mesh(body_mesh(world, b), b);
      mesh = shared;
    } else {
      mesh = add_mesh(body_mesh(world, b), b);
    }
    Json node = {{"name", b.name}, {"mesh", mesh}};
    if (b.moving < 0) {
      node["rotation"] = quaternion_xyzw(b.X_WB);
      node["translation"] = translation(b.X_WB);
    } else if (!steps.empty()) {
      const auto pose = [&](int k) {
        return results.run.steps[static_cast<size_t>(k)].body_poses.at(
            static_cast<size_t>(b.moving));
      };
      node["rotation"] = quaternion_xyzw(pose(steps.front()));
      node["translation"] = translation(pose(steps.front()));
      std::vector<float> rotations, translations;
      for (const int k : steps) {
        const std::vector<float> q = quaternion_xyzw(pose(k));
        const std::vector<float> p = translation(pose(k));
        rotations.insert(rotations.end(), q.begin(), q.end());
        translations.insert(translations.end(), p.begin(), p.end());
      }
      if (input < 0) input = glb.add_floats(times, "SCALAR", true);
      const int node_index = static_cast<int>(doc["nodes"].size());
      for (const auto& [path, values, type] : {std::tuple{"rotation", &rotations, "VEC4"},
                                               std::tuple{"translation", &translations, "VEC3"}}) {
        samplers.push_back({{"input", input},
                            {"interpolation", "STEP"},
                            {"output", glb.add_floats(*values, type)}});
        channels.push_back(
            {{"sampler", samplers.size() - 1}, {"target", {{"node", node_index}, {"path", path}}}});
      }
    }
    root_children.push_back(doc["nodes"].size());
    doc["nodes"].push_back(std::move(node));
  }
  if (!channels.empty()) {
    doc["animations"].push_back(
        {{"name", "motion"}, {"channels", channels}, {"samplers", samplers}});
  }
}

// The template with the title, three.js, its licence and the .glb filled in, in the order the
// tokens stand in it, each searched for after the one before: no filled-in text is searched.
std::string page_with(const ResultsFile& results, const std::string& glb) {
  std::string page(asset(assets::page, assets::page_size));
  size_t from = 0;
  const auto fill = [&](std::string_view token, std::string_view text) {
    const size_t at = page.find(token, from);
    if (at == std::string::npos) {
      throw std::logic_error(fmt::format("viewer template lacks {}", token));
    }
    page.replace(at, token.size(), text);
    from = at + text.size();
  };
  fill("@WIRESIM_TITLE@", reports::xml_escape(results.job_name));
  fill("@WIRESIM_THREE_LICENSE@", asset(assets::license, assets::license_size));
  fill("@WIRESIM_THREE@", asset(assets::three, assets::three_size));
  fill("@WIRESIM_GLB@", base64(glb));
  return page;
}

}  // namespace

std::vector<ViewerMarker> viewer_markers(const ResultsFile& results) {
  // reports::compute_metrics() with the results' own node_s: results_job() has no mesh to
  // derive them from (sim/results_json.h).
  const Job job = results_job(results);
  std::vector<reports::CableMetrics> metrics(results.cables.size());
  for (size_t c = 0; c < results.cables.size(); ++c) metrics[c].cable = results.cables[c].name;
  for (const StepResult& step : results.run.steps) {
    if (step.phase != Phase::kMotion) continue;
    for (size_t c = 0; c < results.cables.size() && c < step.cables.size(); ++c) {
      metrics[c].steps.push_back(
          cable_step_metrics(job.cables[c], step, step.cables[c], results.cables[c].node_s_m));
    }
  }
  std::vector<ViewerMarker> out;
  for (const reports::LimitCheck& check : reports::check_limits(job, metrics, results.run)) {
    if (check.status != reports::CheckStatus::kFailed || check.step < 0) continue;
    ViewerMarker m;
    for (size_t c = 0; c < results.cables.size(); ++c) {
      if (results.cables[c].name == check.cable) m.cable = static_cast<int>(c);
    }
    m.limit = check.limit;
    m.unit = check.unit;
    m.value = check.worst_value;
    m.limit_value = check.limit_value;
    m.step = check.step;
    m.time_s = check.time_s;
    m.s_m = check.s_m;
    m.where = check.where;
    const StepResult& step = results.run.steps.at(static_cast<size_t>(check.step));
    m.p_W = centre_line_W(results.cables[static_cast<size_t>(m.cable)].node_s_m,
                          step.cables.at(static_cast<size_t>(m.cable)), m.s_m);
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<int> viewer_steps(const ResultsFile& results,
                              const std::vector<ViewerMarker>& markers) {
  std::vector<int> motion;
  for (size_t i = 0; i < results.run.steps.size(); ++i) {
    if (results.run.steps[i].phase == Phase::kMotion) motion.push_back(static_cast<int>(i));
  }
  std::set<int> out;
  const size_t every = static_cast<size_t>(std::max(results.render.every, 1));
  for (size_t k = 0; k < motion.size(); ++k) {
    if (k % every == 0 || k + 1 == motion.size()) out.insert(motion[k]);
  }
  for (const ViewerMarker& m : markers) out.insert(m.step);  // index == position (validated)
  return {out.begin(), out.end()};
}

std::string viewer_glb(const ResultsFile& results, const std::vector<int>& steps,
                       const std::vector<ViewerMarker>& markers) {
  GlbBuilder glb;
  Json& doc = glb.json();
  doc["scene"] = 0;
  doc["nodes"] = Json::array();
  doc["meshes"] = Json::array();
  doc["materials"] = Json::array();
  // glTF is y up; the world is z up: the root turns it -90 degrees about x.
  Json root_children = Json::array();
  add_bodies(results, steps, glb, root_children);
  const std::vector<Field> fields = fields_of(results);
  Json step_list = Json::array();
  for (const int k : steps) {
    const StepResult& step = results.run.steps.at(static_cast<size_t>(k));
    if (step.cables.size() != results.cables.size()) {
      throw std::invalid_argument(fmt::format("viewer_glb: step {} has {} cable(s), the results {}",
                                              step.index, step.cables.size(),
                                              results.cables.size()));
    }
    Json cable_meshes = Json::array();
    for (size_t c = 0; c < results.cables.size(); ++c) {
      const ResultsCable& record = results.cables[c];
      const CableStepResult& cable = step.cables[c];
      const std::vector<double>& node_s = record.node_s_m;
      const size_t samples = kSectionSamplesPerElement * (node_s.size() - 1) + 1;
      if (cable.nodes_W.size() != node_s.size() || cable.tangents_W.size() != node_s.size() ||
          cable.sections.size() != samples) {
        throw std::invalid_argument(fmt::format(
            "viewer_glb: step {}: cable '{}' does not fit its record", step.index, record.name));
      }
      const std::vector<double> line_force = sample_line_force(node_s, cable);
      std::vector<float> positions, s;
      std::vector<std::vector<float>> values(fields.size());
      for (size_t i = 0; i < samples; ++i) {
        const SectionSample& x = cable.sections[i];
        const Eigen::Vector3d r = centre_line_W(node_s, cable, x.s_m);
        positions.insert(positions.end(), {static_cast<float>(r.x()), static_cast<float>(r.y()),
                                           static_cast<float>(r.z())});
        s.push_back(static_cast<float>(x.s_m));
        for (size_t f = 0; f < fields.size(); ++f) {
          values[f].push_back(
              static_cast<float>(field_value(fields[f], record.limits, x, line_force[i])));
        }
      }
      Json attributes;
      attributes["POSITION"] = glb.add_floats(positions, "VEC3", true);
      attributes["_S"] = glb.add_floats(s, "SCALAR");
      for (size_t f = 0; f < fields.size(); ++f) {
        attributes[fields[f].attribute] = glb.add_floats(values[f], "SCALAR");
      }
      cable_meshes.push_back(doc["meshes"].size());
      doc["meshes"].push_back(
          {{"name", fmt::format("{} step {}", record.name, step.index)},
           {"primitives", {{{"attributes", attributes}, {"mode", kLineStrip}}}}});
    }
    step_list.push_back({{"index", step.index}, {"time", step.time_s}, {"cables", cable_meshes}});
  }
  // The first step's cables are in the scene, so that any glTF viewer shows a whole picture;
  // the page swaps them per step.
  if (!step_list.empty()) {
    for (const auto& mesh : step_list[0]["cables"]) {
      root_children.push_back(doc["nodes"].size());
      doc["nodes"].push_back({{"name", doc["meshes"][mesh.get<size_t>()]["name"]}, {"mesh", mesh}});
    }
  }
  doc["nodes"].push_back(
      {{"name", "world (z up)"},
       {"rotation", {-std::numbers::sqrt2 / 2, 0.0, 0.0, std::numbers::sqrt2 / 2}},
       {"children", root_children}});
  doc["scenes"] = {{{"nodes", {doc["nodes"].size() - 1}}}};
  Json cables = Json::array();
  for (const ResultsCable& c : results.cables) {
    cables.push_back({{"name", c.name}, {"radius", c.radius_m}, {"length", c.length_m}});
  }
  Json field_list = Json::array();
  for (const Field& f : fields) {
    field_list.push_back({{"key", f.key},
                          {"attribute", f.attribute},
                          {"label", f.label},
                          {"unit", f.unit},
                          {"utilisation", f.utilisation}});
  }
  std::string field = field_key(results.render.field);
  if (std::none_of(fields.begin(), fields.end(), [&](const Field& f) { return f.key == field; })) {
    field = kStress.key;
  }
  Json marker_list = Json::array();
  for (const ViewerMarker& m : markers) {
    marker_list.push_back({{"cable", m.cable},
                           {"limit", m.limit},
                           {"unit", m.unit},
                           {"value", m.value},
                           {"limit_value", m.limit_value},
                           {"step", m.step},
                           {"time", m.time_s},
                           {"s", m.s_m},
                           {"where", m.where},
                           {"point", {m.p_W.x(), m.p_W.y(), m.p_W.z()}}});
  }
  doc["extras"] = {{"wiresim",
                    {{"job", results.job_name},
                     {"root", doc["nodes"].size() - 1},
                     {"cables", cables},
                     {"fields", field_list},
                     {"field", field},
                     {"steps", step_list},
                     {"markers", marker_list}}}};
  if (doc["materials"].empty()) doc.erase("materials");
  return glb.glb();
}

std::string viewer_html(const ResultsFile& results) {
  const std::vector<ViewerMarker> markers = viewer_markers(results);
  return page_with(results, viewer_glb(results, viewer_steps(results, markers), markers));
}

ViewerSummary write_viewer(const ResultsFile& results, const fs::path& dir) {
  ViewerSummary summary;
  const bool any_motion =
      std::any_of(results.run.steps.begin(), results.run.steps.end(),
                  [](const StepResult& s) { return s.phase == Phase::kMotion; });
  if (!any_motion) return summary;
  const std::vector<ViewerMarker> markers = viewer_markers(results);
  const std::vector<int> steps = viewer_steps(results, markers);
  summary.steps = static_cast<int>(steps.size());
  const std::string page = page_with(results, viewer_glb(results, steps, markers));
  const fs::path path = dir / "viewer.html";
  std::ofstream out(path, std::ios::binary);
  if (!out) throw OutputError(path, "create", errno);
  out.write(page.data(), static_cast<std::streamsize>(page.size()));
  out.close();
  if (!out) throw OutputError(path, "write", errno);
  summary.bytes = page.size();
  return summary;
}

}  // namespace wiresim::render
