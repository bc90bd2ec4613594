// libFuzzer target: the bytes as an STL file (read_stl, binary or ASCII), then the mesh as a job's
// mesh body becomes: a TriangleMesh with its BVH, queried at a few points around it. read_stl
// must throw std::runtime_error naming the file or return a mesh whose indices are in range and
// whose vertices are finite; TriangleMesh may refuse it only with std::invalid_argument; a query
// must keep the invariants of SurfaceProjection (contact/contact_body.h): every field finite, a
// unit normal, signed_distance = (p - x) . n and a symmetric curvature.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>

#include "contact/stl_reader.h"
#include "contact/triangle_mesh.h"
#include "fuzz_support.h"

namespace {

using Eigen::Vector3d;

void check_mesh(const wiresim::IndexedMesh& mesh) {
  const auto n = static_cast<int>(mesh.vertices.size());
  for (const Vector3d& v : mesh.vertices) {
    if (!v.allFinite()) wiresim::fuzz::finding("read_stl returned a non-finite vertex");
  }
  for (const Eigen::Vector3i& t : mesh.triangles) {
    if ((t.array() < 0).any() || (t.array() >= n).any()) {
      wiresim::fuzz::finding("read_stl returned a vertex index out of range");
    }
  }
}

void check_query(const wiresim::TriangleMesh& body, const Vector3d& p_W) {
  const wiresim::MeshProjection hit = body.project_detailed(p_W);
  const wiresim::SurfaceProjection& s = hit.surface;
  if (hit.triangle < 0 || hit.triangle >= body.triangle_count()) {
    wiresim::fuzz::finding("projection onto no triangle");
  }
  if (!std::isfinite(s.signed_distance) || !s.point_W.allFinite() || !s.normal_W.allFinite() ||
      !s.dnormal_dp_W.allFinite()) {
    wiresim::fuzz::finding("non-finite projection");
  }
  if (std::abs(s.normal_W.norm() - 1.0) > 1e-9) wiresim::fuzz::finding("normal not of unit length");
  const double scale = std::max(p_W.norm(), s.point_W.norm());
  if (std::abs(s.signed_distance - (p_W - s.point_W).dot(s.normal_W)) > 1e-9 * scale) {
    wiresim::fuzz::finding("signed distance is not (p - x) . n");
  }
  if ((s.dnormal_dp_W - s.dnormal_dp_W.transpose()).norm() > 1e-9 * s.dnormal_dp_W.norm()) {
    wiresim::fuzz::finding("curvature not symmetric");
  }
}

void query_around(const wiresim::TriangleMesh& body, const wiresim::IndexedMesh& mesh) {
  const wiresim::Aabb& box = body.bounds_B();
  const Vector3d centre = box.center();
  const Vector3d extent = box.extent();
  check_query(body, centre);
  for (int corner = 0; corner < 8; ++corner) {
    const Vector3d sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0,
                        (corner & 4) ? 1.0 : -1.0);
    check_query(body, centre + sign.cwiseProduct(extent));  // outside, half a box beyond
  }
  // On and just off the surface, where the sign comes from the pseudo-normals.
  for (std::size_t i = 0; i < mesh.vertices.size() && i < 4; ++i) {
    check_query(body, mesh.vertices[i]);
    check_query(body, mesh.vertices[i] + 1e-3 * extent);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wiresim;
  static fuzz::InputFile file("input.stl");
  const std::filesystem::path& path = file.write(data, size);
  IndexedMesh mesh;
  try {
    mesh = read_stl(path);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find(path.string()) == std::string::npos) {
      fuzz::finding(std::string("message does not name the file: ") + e.what());
    }
    return 0;
  } catch (const std::exception& e) {
    fuzz::finding(std::string("read_stl threw something other than std::runtime_error: ") +
                  e.what());
  }
  check_mesh(mesh);
  try {
    // Welding with a tolerance (merging near corners through a hashing grid) on the same bytes;
    // a tolerance too fine for the coordinates is refused with std::invalid_argument.
    check_mesh(read_stl(path, 1e-6));
  } catch (const std::invalid_argument&) {
  } catch (const std::exception& e) {
    fuzz::finding(std::string("read_stl with a weld tolerance: ") + e.what());
  }
  try {
    const TriangleMesh body(mesh);
    query_around(body, mesh);
  } catch (const std::invalid_argument&) {
    // no triangle of positive area: refused as documented
  } catch (const std::exception& e) {
    fuzz::finding(std::string("TriangleMesh threw something other than std::invalid_argument: ") +
                  e.what());
  }
  return 0;
}
