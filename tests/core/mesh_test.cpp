#include "tabletop/core/mesh.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace tabletop {
namespace {

TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(MeshTest, AreaVolumeCentroidOfATetrahedron) {
  const TriangleMesh m = tetrahedron();
  EXPECT_NEAR(surface_area(m), 1.5 + std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(signed_volume(m), 1.0 / 6, 1e-15);
  EXPECT_EQ(boundary_or_nonmanifold_edges(m), 0u);
  // Three right triangles of area 1/2 with centroids (1/3, 1/3, 0) etc. and the slanted face of
  // area sqrt(3)/2 with centroid (1/3, 1/3, 1/3).
  const double a = 0.5, s = std::sqrt(3.0) / 2;
  const double expected = (a * (1.0 / 3) * 2 + s / 3) / (3 * a + s);
  EXPECT_NEAR(surface_centroid(m).x(), expected, 1e-15);
  EXPECT_NEAR(surface_centroid(m).z(), expected, 1e-15);
}

TEST(MeshTest, OpenMeshesHaveBoundaryEdges) {
  TriangleMesh m = tetrahedron();
  m.faces.pop_back();
  EXPECT_EQ(boundary_or_nonmanifold_edges(m), 3u);
}

TEST(MeshTest, MergedAndTransformed) {
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() << 5, 0, 0;
  const TriangleMesh two = merged(tetrahedron(), transformed(tetrahedron(), shift));
  EXPECT_EQ(two.vertices.size(), 8u);
  EXPECT_EQ(two.faces.size(), 8u);
  EXPECT_NEAR(signed_volume(two), 2.0 / 6, 1e-14);
  EXPECT_NEAR(bounding_box(two).max().x(), 6.0, 1e-15);
}

TEST(MeshTest, CheckMeshNamesTheProblem) {
  TriangleMesh m = tetrahedron();
  m.faces[2][1] = 7;
  try {
    check_mesh(m, "who");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "who: face 2 has vertex index 7, outside [0, 4)");
  }
  m = tetrahedron();
  m.vertices[1].y() = std::nan("");
  EXPECT_THROW(check_mesh(m, "who"), std::invalid_argument);
  EXPECT_TRUE(std::isnan(surface_centroid(TriangleMesh{}).x()));
}

}  // namespace
}  // namespace tabletop
