#include "render/vtk_export.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "beam/hermite.h"
#include "render/tessellate.h"
#include "sim/output_error.h"

namespace wiresim::render {
namespace {

namespace fs = std::filesystem;

constexpr int kPrimitiveSlices = 32;  // segments around a sphere, cylinder or capsule

// Numbers are written in their shortest round-trip form: read back, the same doubles (floats
// for the bodies' points, which come from float STL meshes anyway).
template <typename T>
void data_array(std::string& out, const char* type, const char* name, int components,
                const std::vector<T>& values) {
  out += fmt::format("        <DataArray type=\"{}\" Name=\"{}\"", type, name);
  if (components > 1) out += fmt::format(" NumberOfComponents=\"{}\"", components);
  out += " format=\"ascii\">\n         ";
  for (size_t i = 0; i < values.size(); ++i) {
    out += fmt::format(" {}", values[i]);
    if (i % 12 == 11 && i + 1 < values.size()) out += "\n         ";
  }
  out += "\n        </DataArray>\n";
}

// VTK's "binary" format: base64 of a UInt32 byte count and the values, little-endian.
template <typename T>
std::string base64_block(const std::vector<T>& values) {
  static_assert(sizeof(T) == 4);
  std::vector<unsigned char> raw;
  raw.reserve(4 + 4 * values.size());
  const auto put = [&raw](std::uint32_t x) {
    for (int i = 0; i < 4; ++i) raw.push_back(static_cast<unsigned char>((x >> (8 * i)) & 0xffu));
  };
  put(static_cast<std::uint32_t>(4 * values.size()));
  for (const T& v : values) put(std::bit_cast<std::uint32_t>(v));
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve(4 * ((raw.size() + 2) / 3));
  for (size_t i = 0; i < raw.size(); i += 3) {
    const size_t n = std::min<size_t>(3, raw.size() - i);
    std::uint32_t group = std::uint32_t{raw[i]} << 16;
    if (n > 1) group |= std::uint32_t{raw[i + 1]} << 8;
    if (n > 2) group |= raw[i + 2];
    out += kDigits[(group >> 18) & 63];
    out += kDigits[(group >> 12) & 63];
    out += n > 1 ? kDigits[(group >> 6) & 63] : '=';
    out += n > 2 ? kDigits[group & 63] : '=';
  }
  return out;
}

// The bodies' arrays, large (meshes of thousands of triangles at every step), in binary.
template <typename T>
void binary_array(std::string& out, const char* type, const char* name, int components,
                  const std::vector<T>& values) {
  out += fmt::format("        <DataArray type=\"{}\" Name=\"{}\"", type, name);
  if (components > 1) out += fmt::format(" NumberOfComponents=\"{}\"", components);
  out += " format=\"binary\">\n          " + base64_block(values) + "\n        </DataArray>\n";
}

struct PolyData {
  size_t points = 0;
  std::vector<std::pair<std::string, std::vector<double>>> point_data;
  std::string cell_data_name;
  std::vector<std::int32_t> cell_data;
  std::vector<double> points_W;  // x, y, z per point (cables)
  std::vector<float> points_f;   // or as floats (binary: the bodies)
  const char* cells = "Lines";   // or "Polys"
  bool binary = false;           // cell data, points and cells in VTK's base64 binary format
  std::vector<std::int32_t> connectivity;
  std::vector<std::int32_t> offsets;
};

std::string document(const PolyData& p) {
  const bool lines = std::string_view(p.cells) == "Lines";
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <PolyData>\n";
  out += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
      p.points, lines ? p.offsets.size() : 0, lines ? 0 : p.offsets.size());
  out += "      <PointData";
  if (!p.point_data.empty()) out += fmt::format(" Scalars=\"{}\"", p.point_data[1].first);
  out += ">\n";
  for (const auto& [name, values] : p.point_data) {
    data_array(out, "Float64", name.c_str(), 1, values);
  }
  out += "      </PointData>\n      <CellData Scalars=\"" + p.cell_data_name + "\">\n";
  const auto ints = [&](const char* name, const std::vector<std::int32_t>& values) {
    if (p.binary) {
      binary_array(out, "Int32", name, 1, values);
    } else {
      data_array(out, "Int32", name, 1, values);
    }
  };
  ints(p.cell_data_name.c_str(), p.cell_data);
  out += "      </CellData>\n      <Points>\n";
  if (p.binary) {
    binary_array(out, "Float32", "Points", 3, p.points_f);
  } else {
    data_array(out, "Float64", "Points", 3, p.points_W);
  }
  out += fmt::format("      </Points>\n      <{}>\n", p.cells);
  ints("connectivity", p.connectivity);
  ints("offsets", p.offsets);
  out += fmt::format("      </{}>\n    </Piece>\n  </PolyData>\n</VTKFile>\n", p.cells);
  return out;
}

// The body's triangles in its frame B.
void body_triangles(const WorldRecord& world, const WorldBody& b,
                    std::vector<Eigen::Vector3d>& points_B, std::vector<std::int32_t>& triangles) {
  points_B.clear();
  triangles.clear();
  if (b.shape == WorldShape::kMesh) {
    const IndexedMesh& m = *world.meshes.at(static_cast<size_t>(b.mesh)).mesh;
    points_B = m.vertices;
    for (const Eigen::Vector3i& t : m.triangles) {
      for (int c = 0; c < 3; ++c) triangles.push_back(t[c]);
    }
    return;
  }
  TriMesh mesh;
  switch (b.shape) {
    case WorldShape::kSphere:
      mesh = tessellate_sphere(b.radius_m, kPrimitiveSlices, kPrimitiveSlices / 2);
      break;
    case WorldShape::kCylinder:
      mesh = tessellate_cylinder(b.radius_m, b.length_m, kPrimitiveSlices);
      break;
    case WorldShape::kCapsule:
      mesh = tessellate_capsule(b.radius_m, b.length_m, kPrimitiveSlices, kPrimitiveSlices / 2);
      break;
    case WorldShape::kBox:
      mesh = tessellate_box(b.half_extents_m);
      break;
    case WorldShape::kMesh:
    case WorldShape::kPlane:
      return;
  }
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    points_B.emplace_back(mesh.positions[3 * i], mesh.positions[3 * i + 1],
                          mesh.positions[3 * i + 2]);
  }
  for (const std::uint32_t i : mesh.indices) triangles.push_back(static_cast<std::int32_t>(i));
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw OutputError(path, "create", errno);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw OutputError(path, "write", errno);
}

}  // namespace

std::vector<int> vtk_steps(const ResultsFile& results) {
  std::vector<int> motion;
  for (size_t i = 0; i < results.run.steps.size(); ++i) {
    if (results.run.steps[i].phase == Phase::kMotion) motion.push_back(static_cast<int>(i));
  }
  std::vector<int> out;
  const size_t every = static_cast<size_t>(std::max(results.render.every, 1));
  for (size_t k = 0; k < motion.size(); ++k) {
    if (k % every == 0 || k + 1 == motion.size()) out.push_back(motion[k]);
  }
  return out;
}

std::string cables_vtp(const ResultsFile& results, const StepResult& step) {
  if (step.cables.size() != results.cables.size()) {
    throw std::invalid_argument(fmt::format("cables_vtp: step {} has {} cable(s), the results {}",
                                            step.index, step.cables.size(), results.cables.size()));
  }
  const auto any = [&](auto has) {
    return std::any_of(results.cables.begin(), results.cables.end(), has);
  };
  const bool torsion =
      any([](const ResultsCable& c) { return c.model == CableModelKind::kTorsion; });
  const bool bend =
      any([](const ResultsCable& c) { return c.limits.min_bend_radius_m.has_value(); });
  const bool stress = any([](const ResultsCable& c) { return c.limits.max_stress_Pa.has_value(); });
  const bool twist =
      any([](const ResultsCable& c) { return c.limits.max_twist_rate_radpm.has_value(); });
  PolyData p;
  std::vector<double> s, stress_max, stress_bending, strain, curvature, twist_rate, contact;
  std::vector<double> bend_u, stress_u, twist_u, utilisation;
  p.cell_data_name = "cable";
  for (size_t c = 0; c < results.cables.size(); ++c) {
    const ResultsCable& record = results.cables[c];
    const CableStepResult& cable = step.cables[c];
    const std::vector<double>& node_s = record.node_s_m;
    const size_t elements = node_s.size() - 1;
    const size_t samples = kSectionSamplesPerElement * elements + 1;
    if (cable.nodes_W.size() != node_s.size() || cable.tangents_W.size() != node_s.size() ||
        cable.sections.size() != samples) {
      throw std::invalid_argument(fmt::format(
          "cables_vtp: step {}: cable '{}' does not fit its record", step.index, record.name));
    }
    const size_t first = p.points;
    for (size_t e = 0; e < elements; ++e) {
      const double h = node_s[e + 1] - node_s[e];
      const Eigen::Vector3d* q[4] = {&cable.nodes_W[e], &cable.tangents_W[e], &cable.nodes_W[e + 1],
                                     &cable.tangents_W[e + 1]};
      for (int k = 0; k < kSectionSamplesPerElement; ++k) {
        const HermiteBasis b = hermite_basis(-1.0 + 2.0 * k / kSectionSamplesPerElement, h);
        Eigen::Vector3d r = Eigen::Vector3d::Zero();
        for (int j = 0; j < 4; ++j) r += b.value[j] * *q[j];
        p.points_W.insert(p.points_W.end(), {r.x(), r.y(), r.z()});
      }
    }
    const Eigen::Vector3d& last = cable.nodes_W.back();
    p.points_W.insert(p.points_W.end(), {last.x(), last.y(), last.z()});
    std::vector<double> line_force(samples, 0.0);
    for (const ContactResult& k : cable.contact) {
      const size_t e = std::min(static_cast<size_t>(std::max(k.element, 0)), elements - 1);
      const double within = (k.s_m - node_s[e]) / (node_s[e + 1] - node_s[e]);
      const long i = std::lround((static_cast<double>(e) + within) * kSectionSamplesPerElement);
      const size_t at = static_cast<size_t>(std::clamp<long>(i, 0, static_cast<long>(samples) - 1));
      line_force[at] = std::max(line_force[at], k.line_force_N_m);
    }
    const LimitsSpec& l = record.limits;
    for (size_t i = 0; i < samples; ++i) {
      const SectionSample& x = cable.sections[i];
      s.push_back(x.s_m);
      stress_max.push_back(x.stress_max_Pa);
      stress_bending.push_back(x.stress_bending_Pa);
      strain.push_back(x.axial_strain);
      curvature.push_back(x.curvature_1_m);
      twist_rate.push_back(x.twist_rate_radpm);
      contact.push_back(line_force[i]);
      const double b = l.min_bend_radius_m && std::isfinite(x.bend_radius_m)
                           ? *l.min_bend_radius_m / x.bend_radius_m
                           : 0.0;
      const double st = l.max_stress_Pa ? x.stress_max_Pa / *l.max_stress_Pa : 0.0;
      const double tw =
          l.max_twist_rate_radpm ? std::abs(x.twist_rate_radpm) / *l.max_twist_rate_radpm : 0.0;
      bend_u.push_back(b);
      stress_u.push_back(st);
      twist_u.push_back(tw);
      utilisation.push_back(std::max({b, st, tw}));
    }
    p.points += samples;
    for (size_t i = 0; i < samples; ++i)
      p.connectivity.push_back(static_cast<std::int32_t>(first + i));
    p.offsets.push_back(static_cast<std::int32_t>(p.points));
    p.cell_data.push_back(static_cast<std::int32_t>(c));
  }
  p.point_data.emplace_back("s", std::move(s));
  p.point_data.emplace_back("stress_max", std::move(stress_max));
  p.point_data.emplace_back("stress_bending", std::move(stress_bending));
  p.point_data.emplace_back("axial_strain", std::move(strain));
  p.point_data.emplace_back("curvature", std::move(curvature));
  if (torsion) p.point_data.emplace_back("twist_rate", std::move(twist_rate));
  p.point_data.emplace_back("contact_line_force", std::move(contact));
  if (bend) p.point_data.emplace_back("bend_utilisation", std::move(bend_u));
  if (stress) p.point_data.emplace_back("stress_utilisation", std::move(stress_u));
  if (twist) p.point_data.emplace_back("twist_utilisation", std::move(twist_u));
  if (bend || stress || twist) p.point_data.emplace_back("utilisation", std::move(utilisation));
  return document(p);
}

std::string bodies_vtp(const ResultsFile& results, const StepResult& step, bool moving) {
  const WorldRecord& world = results.run.world;
  PolyData p;
  p.cells = "Polys";
  p.binary = true;
  p.cell_data_name = "body";
  std::vector<Eigen::Vector3d> points_B;
  std::vector<std::int32_t> triangles;
  for (size_t i = 0; i < world.bodies.size(); ++i) {
    const WorldBody& b = world.bodies[i];
    if (b.shape == WorldShape::kPlane || (b.moving >= 0) != moving) continue;
    body_triangles(world, b, points_B, triangles);
    const Eigen::Isometry3d X_WB = body_pose(b, step);
    const std::int32_t first = static_cast<std::int32_t>(p.points);
    for (const Eigen::Vector3d& v : points_B) {
      const Eigen::Vector3d w = X_WB * v;
      p.points_f.insert(p.points_f.end(), {static_cast<float>(w.x()), static_cast<float>(w.y()),
                                           static_cast<float>(w.z())});
    }
    p.points += points_B.size();
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
      for (size_t c = 0; c < 3; ++c) p.connectivity.push_back(first + triangles[t + c]);
      p.offsets.push_back(static_cast<std::int32_t>(p.connectivity.size()));
      p.cell_data.push_back(static_cast<std::int32_t>(i));
    }
  }
  return document(p);
}

std::string vtk_collection(const ResultsFile& results, const std::vector<int>& steps) {
  const WorldRecord& world = results.run.world;
  const bool any_moving = world.moving_bodies > 0;
  const bool any_fixed = std::any_of(world.bodies.begin(), world.bodies.end(), [](const auto& b) {
    return b.moving < 0 && b.shape != WorldShape::kPlane;
  });
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const int k : steps) {
    const StepResult& step = results.run.steps.at(static_cast<size_t>(k));
    const std::string t = fmt::format("{}", step.time_s);
    out += fmt::format("    <DataSet timestep=\"{}\" part=\"0\" file=\"cables_{:05d}.vtp\"/>\n", t,
                       step.index);
    if (any_moving) {
      out += fmt::format("    <DataSet timestep=\"{}\" part=\"1\" file=\"bodies_{:05d}.vtp\"/>\n",
                         t, step.index);
    }
    if (any_fixed) {
      out += fmt::format("    <DataSet timestep=\"{}\" part=\"2\" file=\"world.vtp\"/>\n", t);
    }
  }
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

VtkSummary write_vtk(const ResultsFile& results, const fs::path& dir) {
  VtkSummary summary;
  const fs::path vtk = dir / "vtk";
  std::error_code ec;
  fs::create_directories(vtk, ec);
  if (ec) throw OutputError(vtk, "create the folder", ec.message());
  const std::vector<int> steps = vtk_steps(results);
  const WorldRecord& world = results.run.world;
  const auto put = [&](const std::string& name, const std::string& text) {
    write_text(vtk / name, text);
    summary.files.push_back("vtk/" + name);
  };
  for (const int k : steps) {
    const StepResult& step = results.run.steps[static_cast<size_t>(k)];
    put(fmt::format("cables_{:05d}.vtp", step.index), cables_vtp(results, step));
    if (world.moving_bodies > 0) {
      put(fmt::format("bodies_{:05d}.vtp", step.index), bodies_vtp(results, step, true));
    }
  }
  if (!steps.empty() &&
      std::any_of(world.bodies.begin(), world.bodies.end(), [](const WorldBody& b) {
        return b.moving < 0 && b.shape != WorldShape::kPlane;
      })) {
    put("world.vtp", bodies_vtp(results, results.run.steps[static_cast<size_t>(steps[0])], false));
  }
  put("wiresim.pvd", vtk_collection(results, steps));
  summary.steps = static_cast<int>(steps.size());
  return summary;
}

}  // namespace wiresim::render
