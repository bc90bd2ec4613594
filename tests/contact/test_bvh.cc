#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "contact/bvh.h"
#include "contact/mesh_shapes.h"
#include "contact/triangle_closest_point.h"

namespace wiresim {
namespace {

using Eigen::Vector3d;

TEST(Bvh, NearestMatchesBruteForce) {
  const IndexedMesh mesh = make_cylinder_mesh(Vector3d::Zero(), Vector3d(0.2, 0.1, 1.0), 0.3, 200);
  std::vector<Aabb> boxes;
  for (const auto& t : mesh.triangles) {
    Aabb b;
    for (int c = 0; c < 3; ++c) b.extend(mesh.vertices[t[c]]);
    boxes.push_back(b);
  }
  const Bvh bvh(boxes);
  // Median split: depth ceil(log2(n / leaf)) + 1 at most.
  const int n = static_cast<int>(boxes.size());
  EXPECT_LE(bvh.depth(), static_cast<int>(std::ceil(std::log2(n / double(Bvh::kLeafSize)))) + 1);
  const auto distance2 = [&](const Vector3d& p, int t) {
    const auto& tri = mesh.triangles[t];
    return (p - closest_point_on_triangle(p, mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                                          mesh.vertices[tri[2]])
                    .point)
        .squaredNorm();
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.5);
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d p(u(rng), u(rng), u(rng));
    int visited = 0;
    const BvhHit hit = bvh.nearest(p, [&](int t) {
      ++visited;
      return distance2(p, t);
    });
    double best = std::numeric_limits<double>::infinity();
    for (int t = 0; t < n; ++t) best = std::min(best, distance2(p, t));
    EXPECT_EQ(hit.squared_distance, best);
    EXPECT_EQ(distance2(p, hit.primitive), best);
    EXPECT_LT(visited, n);  // pruning works
  }
}

TEST(Bvh, SinglePrimitiveAndBadInput) {
  const Bvh one({Aabb{Vector3d::Zero(), Vector3d::Ones()}});
  const BvhHit hit = one.nearest(Vector3d(5.0, 0.0, 0.0), [](int) { return 16.0; });
  EXPECT_EQ(hit.primitive, 0);
  EXPECT_EQ(hit.squared_distance, 16.0);
  EXPECT_THROW(Bvh(std::vector<Aabb>{}), std::invalid_argument);
  EXPECT_THROW(Bvh(std::vector<Aabb>{Aabb{}}), std::invalid_argument);
}

TEST(Bvh, BoxLowerBound) {
  const Aabb box{Vector3d::Zero(), Vector3d::Ones()};
  EXPECT_EQ(Bvh::squared_distance_to_box(Vector3d(0.5, 0.5, 0.5), box), 0.0);
  EXPECT_EQ(Bvh::squared_distance_to_box(Vector3d(2.0, 3.0, 0.5), box), 5.0);
}

}  // namespace
}  // namespace wiresim
