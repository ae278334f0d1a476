#include "tabletop/shape/mesh_deviation.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tabletop/synth/household_meshes.hpp"

namespace tabletop::shape {
namespace {

// Exact distances computed in double precision: a few ulps of the coordinates.
constexpr double kDistanceTolerance_m = 1e-12;

// Chi-square critical values at p = 0.001 (SciPy: scipy.stats.chi2.ppf(0.999, dof)).
constexpr double kChi2Crit1Dof = 10.827566170662733;
constexpr double kChi2Crit3Dof = 16.26623619623813;

TEST(MeshDeviationTest, IdenticalMeshesDeviateByZero) {
  const TriangleMesh mug = synth::mug_mesh(0.04, 0.005, 0.006, 0.1, 0.025, 0.006);
  Rng rng(1);
  const MeshDeviation d = mesh_deviation(mug, mug, 5000, rng);
  ASSERT_EQ(d.status, "ok");
  EXPECT_EQ(d.stats.samples, 5000u);
  EXPECT_LE(d.stats.max, kDistanceTolerance_m);
  EXPECT_GE(d.stats.min, 0.0);
}

TEST(MeshDeviationTest, ConcentricBoxesDeviateByTheirOffset) {
  // Every point of the inner box's surface is nearest to the outer box's face parallel to its own
  // face, at exactly the offset (edges and corners included: the outer faces extend past them).
  const double d = 0.013;
  const TriangleMesh inner = synth::box_mesh(0.1, 0.2, 0.3);
  TriangleMesh outer = synth::box_mesh(0.1 + 2 * d, 0.2 + 2 * d, 0.3 + 2 * d);
  for (Eigen::Vector3d& v : outer.vertices) v.z() -= d;
  Rng rng(2);
  const MeshDeviation dev = mesh_deviation(inner, outer, 4000, rng);
  ASSERT_EQ(dev.status, "ok");
  EXPECT_NEAR(dev.stats.min, d, kDistanceTolerance_m);
  EXPECT_NEAR(dev.stats.max, d, kDistanceTolerance_m);
  EXPECT_NEAR(dev.stats.median, d, kDistanceTolerance_m);
  EXPECT_NEAR(dev.stats.mean, d, kDistanceTolerance_m);
}

TEST(MeshDeviationTest, DistancesToASingleTriangleAreAnalytic) {
  TriangleMesh t;
  t.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  t.faces = {{0, 1, 2}};
  const std::vector<double> d =
      distances_to_mesh({{0.2, 0.2, 0.5}, {2, 0, 0}, {-3, -4, 0}, {1, 1, 0}}, t);
  EXPECT_NEAR(d[0], 0.5, kDistanceTolerance_m);             // above the face
  EXPECT_NEAR(d[1], 1.0, kDistanceTolerance_m);             // beyond vertex (1, 0, 0)
  EXPECT_NEAR(d[2], 5.0, kDistanceTolerance_m);             // beyond the origin vertex
  EXPECT_NEAR(d[3], std::sqrt(0.5), kDistanceTolerance_m);  // beyond the hypotenuse
}

TEST(SampleSurfaceTest, FacesAreChosenByArea) {
  // Two triangles of areas 1 and 3.
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {10, 0, 0}, {13, 0, 0}, {10, 2, 0}};
  m.faces = {{0, 1, 2}, {3, 4, 5}};
  Rng rng(3);
  const std::size_t n = 20000;
  const auto pts = sample_surface(m, n, rng);
  double in_first = 0;
  for (const auto& p : pts) in_first += p.x() < 5 ? 1 : 0;
  const double e1 = 0.25 * n, e2 = 0.75 * n;
  const double chi2 =
      (in_first - e1) * (in_first - e1) / e1 + (n - in_first - e2) * (n - in_first - e2) / e2;
  EXPECT_LT(chi2, kChi2Crit1Dof);
}

TEST(SampleSurfaceTest, PointsAreUniformWithinAFace) {
  // The midpoint subdivision splits a triangle into four of equal area: corner triangles at
  // each vertex (barycentric coordinate of that vertex > 1/2) and the middle one.
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {3, 0, 0}, {1, 2, 0}};
  m.faces = {{0, 1, 2}};
  Rng rng(4);
  const std::size_t n = 20000;
  double counts[4] = {0, 0, 0, 0};
  const Eigen::Vector3d a = m.vertices[0], b = m.vertices[1], c = m.vertices[2];
  for (const auto& p : sample_surface(m, n, rng)) {
    // Barycentric coordinates in the plane z = 0.
    Eigen::Matrix2d t;
    t << (b - a).head<2>(), (c - a).head<2>();
    const Eigen::Vector2d lb = t.inverse() * (p - a).head<2>();
    const double l[3] = {1 - lb.x() - lb.y(), lb.x(), lb.y()};
    int region = 3;
    for (int k = 0; k < 3; ++k)
      if (l[k] > 0.5) region = k;
    counts[region] += 1;
  }
  double chi2 = 0;
  for (double c4 : counts) chi2 += (c4 - 0.25 * n) * (c4 - 0.25 * n) / (0.25 * n);
  EXPECT_LT(chi2, kChi2Crit3Dof);
}

TEST(SummarizeDistancesTest, QuartilesInterpolateLikeNumpy) {
  // numpy.percentile([4, 1, 3, 2], [25, 50, 75]) = [1.75, 2.5, 3.25].
  const DeviationStats s = summarize_distances({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(s.q1, 1.75);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_TRUE(std::isnan(summarize_distances({}).median));
}

TEST(MeshDeviationTest, DegenerateInputs) {
  const TriangleMesh box = synth::box_mesh(0.1, 0.1, 0.1);
  Rng rng(5);
  // An empty reconstruction, or one of zero-area faces only: a status, not an exception.
  EXPECT_EQ(mesh_deviation(box, TriangleMesh{}, 10, rng).status, "empty_reconstruction");
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};  // collinear
  flat.faces = {{0, 1, 2}};
  EXPECT_EQ(mesh_deviation(box, flat, 10, rng).status, "empty_reconstruction");
  // A truth without area cannot be sampled.
  EXPECT_THROW(mesh_deviation(flat, box, 10, rng), std::invalid_argument);
  EXPECT_THROW(distances_to_mesh({{0, 0, 0}}, flat), std::invalid_argument);
  // Indices out of range.
  TriangleMesh broken = box;
  broken.faces[3] = {0, 1, 99};
  EXPECT_THROW(mesh_deviation(box, broken, 10, rng), std::invalid_argument);
}

TEST(MeshDeviationTest, NonManifoldMeshesAreMeasuredAsTriangleSoups) {
  // A documented result, not an error: a box with a fin (a third face on one of its edges) and
  // a dangling open triangle is still a set of triangles to sample and to measure against.
  TriangleMesh odd = synth::box_mesh(0.1, 0.1, 0.1);
  const int base = static_cast<int>(odd.vertices.size());
  odd.vertices.push_back(odd.vertices[odd.faces[0][0]] + Eigen::Vector3d(0, 0, 0.2));
  odd.faces.emplace_back(odd.faces[0][0], odd.faces[0][1], base);  // third face on an edge
  EXPECT_GT(boundary_or_nonmanifold_edges(odd), 0u);
  Rng rng(8);
  const MeshDeviation self = mesh_deviation(odd, odd, 2000, rng);
  EXPECT_EQ(self.status, "ok");
  EXPECT_LT(self.stats.max, 1e-12);
  // Against the plain box, only the fin's samples are off (the box's own faces match exactly).
  const MeshDeviation vs_box = mesh_deviation(odd, synth::box_mesh(0.1, 0.1, 0.1), 4000, rng);
  EXPECT_EQ(vs_box.status, "ok");
  EXPECT_LT(vs_box.stats.median, 1e-12);
  EXPECT_GT(vs_box.stats.max, 0.01);
}

}  // namespace
}  // namespace tabletop::shape
