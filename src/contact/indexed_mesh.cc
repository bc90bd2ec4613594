#include "contact/indexed_mesh.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace wiresim {
namespace {

using Key = std::array<std::int64_t, 3>;

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = 1469598103934665603ULL;
    for (const std::int64_t v : k) {
      h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h);
  }
};

// Exact welding keys on the bit pattern; +0.0 added so -0.0 and 0.0 weld.
Key exact_key(const Eigen::Vector3d& p) {
  Key k;
  for (int i = 0; i < 3; ++i) k[i] = std::bit_cast<std::int64_t>(p[i] + 0.0);
  return k;
}

}  // namespace

IndexedMesh weld_vertices(const std::vector<Eigen::Vector3d>& corners, double tolerance) {
  if (corners.size() % 3 != 0) {
    throw std::invalid_argument("weld_vertices: corner count is not a multiple of 3");
  }
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) {
    throw std::invalid_argument("weld_vertices: tolerance must be finite and >= 0");
  }
  IndexedMesh mesh;
  std::vector<int> index_of_corner(corners.size());
  if (tolerance == 0.0) {
    std::unordered_map<Key, int, KeyHash> cells;
    cells.reserve(corners.size());
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const auto [it, inserted] =
          cells.try_emplace(exact_key(corners[c]), static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.push_back(corners[c]);
      index_of_corner[c] = it->second;
    }
  } else {
    // Grid of cell size tolerance: a vertex within tolerance lies in one of the 27 cells around.
    constexpr double kMaxCell = 4.0e18;  // well inside int64
    // Several vertices may share a cell (they are up to sqrt(3) tolerance apart).
    std::unordered_multimap<Key, int, KeyHash> cells;
    cells.reserve(corners.size());
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const Eigen::Vector3d g = (corners[c] / tolerance).array().floor();
      if (!(g.cwiseAbs().maxCoeff() < kMaxCell)) {
        throw std::invalid_argument("weld_vertices: tolerance too small for the coordinates");
      }
      const Key cell{static_cast<std::int64_t>(g.x()), static_cast<std::int64_t>(g.y()),
                     static_cast<std::int64_t>(g.z())};
      int found = -1;
      for (std::int64_t dx = -1; dx <= 1 && found < 0; ++dx) {
        for (std::int64_t dy = -1; dy <= 1 && found < 0; ++dy) {
          for (std::int64_t dz = -1; dz <= 1 && found < 0; ++dz) {
            const Key near{cell[0] + dx, cell[1] + dy, cell[2] + dz};
            const auto [first, last] = cells.equal_range(near);
            for (auto it = first; it != last && found < 0; ++it) {
              if ((mesh.vertices[it->second] - corners[c]).norm() <= tolerance) found = it->second;
            }
          }
        }
      }
      if (found < 0) {
        found = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(corners[c]);
        cells.emplace(cell, found);
      }
      index_of_corner[c] = found;
    }
  }

  mesh.triangles.reserve(corners.size() / 3);
  for (std::size_t t = 0; t < corners.size() / 3; ++t) {
    const Eigen::Vector3i tri(index_of_corner[3 * t], index_of_corner[3 * t + 1],
                              index_of_corner[3 * t + 2]);
    if (tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0]) mesh.triangles.push_back(tri);
  }
  return mesh;
}

}  // namespace wiresim
