#include <stdexcept>

#include <gtest/gtest.h>

#include "contact/indexed_mesh.h"

namespace wiresim {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3i;

TEST(WeldVertices, SharedCornersBecomeOneVertex) {
  // Two triangles of a unit square, as an STL stores them: six corners, four distinct.
  const std::vector<Vector3d> soup = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(1, 1, 0),
                                      Vector3d(0, 0, 0), Vector3d(1, 1, 0), Vector3d(0, 1, 0)};
  const IndexedMesh mesh = weld_vertices(soup);
  ASSERT_EQ(mesh.vertices.size(), 4U);
  ASSERT_EQ(mesh.triangles.size(), 2U);
  EXPECT_EQ(mesh.triangles[0], Vector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles[1], Vector3i(0, 2, 3));
}

TEST(WeldVertices, NegativeZeroWeldsWithZero) {
  const std::vector<Vector3d> soup = {Vector3d(0, 0, 0),    Vector3d(1, 0, 0), Vector3d(0, 1, 0),
                                      Vector3d(-0.0, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)};
  EXPECT_EQ(weld_vertices(soup).vertices.size(), 4U);
}

TEST(WeldVertices, ToleranceMergesNearbyCornersOnly) {
  const std::vector<Vector3d> soup = {Vector3d(0, 0, 0),    Vector3d(1, 0, 0),
                                      Vector3d(0, 1, 0),    Vector3d(1e-7, 0, 0),
                                      Vector3d(0, 1, 1e-7), Vector3d(0, 0, 1)};
  EXPECT_EQ(weld_vertices(soup).vertices.size(), 6U);  // exact: nothing merges
  EXPECT_EQ(weld_vertices(soup, 1e-6).vertices.size(), 4U);
  EXPECT_EQ(weld_vertices(soup, 1e-8).vertices.size(), 6U);
}

TEST(WeldVertices, CollapsedTrianglesAreDroppedAndBadInputRejected) {
  const std::vector<Vector3d> soup = {Vector3d(0, 0, 0), Vector3d(1e-9, 0, 0), Vector3d(0, 1, 0)};
  EXPECT_EQ(weld_vertices(soup).triangles.size(), 1U);
  EXPECT_EQ(weld_vertices(soup, 1e-6).triangles.size(), 0U);
  EXPECT_THROW((void)weld_vertices({Vector3d::Zero()}), std::invalid_argument);
  EXPECT_THROW((void)weld_vertices(soup, -1.0), std::invalid_argument);
  EXPECT_THROW(
      (void)weld_vertices({Vector3d(1e300, 0, 0), Vector3d::Zero(), Vector3d::UnitY()}, 1e-300),
      std::invalid_argument);
}

}  // namespace
}  // namespace wiresim
