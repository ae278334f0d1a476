// Outlier removal, normals, Poisson reconstruction and the Delaunay baseline on analytic shapes.
#include "tabletop/shape/surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "tabletop/shape/mesh_deviation.hpp"

namespace tabletop::shape {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Directed edges not matched by their reverse: 0 for a closed, consistently oriented mesh.
std::size_t unmatched_directed_edges(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      count[{a, b}] += 1;
      count[{b, a}] -= 1;
    }
  std::size_t n = 0;
  for (const auto& [e, c] : count) n += c != 0;
  return n / 2;
}

std::vector<Eigen::Vector3d> grid_plane(int n, double spacing) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      pts.emplace_back(i * spacing, j * spacing, 0.1 * i * spacing + 0.2 * j * spacing);
  return pts;
}

// n points on a sphere of radius r about c (a Fibonacci lattice: near-uniform, deterministic).
std::vector<Eigen::Vector3d> sphere_points(int n, double r, const Eigen::Vector3d& c) {
  std::vector<Eigen::Vector3d> pts;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - 2 * (i + 0.5) / n, rho = std::sqrt(1 - z * z), phi = golden * i;
    pts.push_back(c + r * Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z));
  }
  return pts;
}

TEST(RemoveOutliers, DropsFarPointsAndKeepsThePlane) {
  std::vector<Eigen::Vector3d> pts = grid_plane(20, 0.005);
  const std::size_t plane = pts.size();
  for (int k = 0; k < 5; ++k) pts.emplace_back(0.5 + 0.1 * k, -0.3, 0.4);
  const std::vector<std::size_t> kept = remove_outliers(pts, 8, 2.0);
  ASSERT_EQ(kept.size(), plane);
  for (std::size_t i = 0; i < plane; ++i) EXPECT_EQ(kept[i], i);
  EXPECT_EQ(remove_outliers({{0, 0, 0}, {1, 1, 1}}, 8, 1.0).size(), 2u);  // too few to judge
  EXPECT_THROW(remove_outliers(pts, 0, 1.0), std::invalid_argument);
  pts[3].x() = NAN;
  EXPECT_THROW(remove_outliers(pts, 8, 1.0), std::invalid_argument);
}

TEST(EstimateNormals, PlaneNormalFacesTheViewpointAndCollinearHasNone) {
  const std::vector<Eigen::Vector3d> pts = grid_plane(10, 0.01);
  const Eigen::Vector3d truth = Eigen::Vector3d(-0.1, -0.2, 1).normalized();
  for (const Eigen::Vector3d& view : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1)}) {
    const auto n = estimate_normals(pts, 8, view);
    for (const auto& v : n) {
      ASSERT_TRUE(v.allFinite());
      EXPECT_NEAR(std::abs(v.dot(truth)), 1.0, 1e-9);
      EXPECT_GT(v.dot(truth) * view.z(), 0);
    }
  }
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(0.01 * i, 0.02 * i, 0);
  for (const auto& v : estimate_normals(line, 5, {0, 0, 1})) EXPECT_FALSE(v.allFinite());
  for (const auto& v : estimate_normals({{0, 0, 0}, {1, 0, 0}}, 5, {0, 0, 1}))
    EXPECT_FALSE(v.allFinite());
  EXPECT_THROW(estimate_normals(pts, 2, {0, 0, 1}), std::invalid_argument);
}

// The outward normals of points on a sphere about the origin.
std::vector<Eigen::Vector3d> outward_normals(const std::vector<Eigen::Vector3d>& pts) {
  std::vector<Eigen::Vector3d> normals;
  normals.reserve(pts.size());
  for (const auto& p : pts) normals.push_back(p.normalized());
  return normals;
}

// What poisson_mesh says of params on a small sphere: its std::invalid_argument, else
// "accepted".
std::string poisson_refusal(const PoissonParams& params) {
  const auto pts = sphere_points(500, 0.05, Eigen::Vector3d::Zero());
  try {
    poisson_mesh(pts, outward_normals(pts), {}, params);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(PoissonMesh, ReconstructsASphereClosedAndDeterministically) {
  const Eigen::Vector3d c(0.1, -0.05, 0.2);
  const double r = 0.05;
  const auto pts = sphere_points(3000, r, c);
  std::vector<Eigen::Vector3d> normals;
  for (const auto& p : pts) normals.push_back((p - c).normalized());
  PoissonParams params;
  params.depth = 7;
  const TriangleMesh a = poisson_mesh(pts, normals, {}, params);
  ASSERT_GT(a.faces.size(), 1000u);
  check_mesh(a, "poisson");
  EXPECT_EQ(boundary_or_nonmanifold_edges(a), 0u);
  EXPECT_GT(signed_volume(a), 0);  // outward faces
  // Every vertex within a fraction of a depth-7 cell (0.11 m / 128 = 0.86 mm) of the sphere.
  for (const auto& v : a.vertices) ASSERT_LT(std::abs((v - c).norm() - r), 0.0009);
  const TriangleMesh b = poisson_mesh(pts, normals, {}, params);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) ASSERT_EQ(a.vertices[i], b.vertices[i]);
  for (std::size_t i = 0; i < a.faces.size(); ++i) ASSERT_EQ(a.faces[i], b.faces[i]);
  // With confidence: a different mesh, deterministic as well, still closed.
  std::vector<double> conf(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) conf[i] = pts[i].z() > c.z() ? 1.0 : 0.5;
  const TriangleMesh ca = poisson_mesh(pts, normals, conf, params);
  const TriangleMesh cb = poisson_mesh(pts, normals, conf, params);
  ASSERT_EQ(ca.vertices.size(), cb.vertices.size());
  for (std::size_t i = 0; i < ca.vertices.size(); ++i) ASSERT_EQ(ca.vertices[i], cb.vertices[i]);
  EXPECT_EQ(boundary_or_nonmanifold_edges(ca), 0u);
}

TEST(PoissonMesh, DegenerateInputsGiveAnEmptyMeshOrAClearError) {
  EXPECT_TRUE(poisson_mesh({}, {}, {}, {}).faces.empty());
  const std::vector<Eigen::Vector3d> three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<Eigen::Vector3d> up(3, Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(poisson_mesh(three, up, {}, {}).faces.empty());
  // Points without a normal are dropped before the count.
  const auto pts = sphere_points(100, 0.05, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> nan_normals(pts.size(), Eigen::Vector3d::Constant(NAN));
  EXPECT_TRUE(poisson_mesh(pts, nan_normals, {}, {}).faces.empty());
  EXPECT_THROW(poisson_mesh(three, {}, {}, {}), std::invalid_argument);
  EXPECT_THROW(poisson_mesh(three, up, {0.5, 1.5, 0.5}, {}), std::invalid_argument);
  EXPECT_THROW(poisson_mesh(three, up, {}, PoissonParams{.depth = 0}), std::invalid_argument);
}

// PCL's Poisson crashes at degree 1 and aborts at 3 to 5 (an uncaught exception from its
// B-spline up-sampling); poisson_mesh refuses every degree but 2 before PCL sees it.
TEST(PoissonMesh, ADegreePclCannotRunIsRefusedNamingIt) {
  for (int degree : {0, 1, 3, 5, 6})
    EXPECT_EQ(poisson_refusal(PoissonParams{.degree = degree}),
              "poisson_mesh: degree = " + std::to_string(degree) +
                  " (PCL's Poisson supports only degree 2)");
  const auto pts = sphere_points(500, 0.05, Eigen::Vector3d::Zero());
  EXPECT_FALSE(
      poisson_mesh(pts, outward_normals(pts), {}, PoissonParams{.degree = 2}).faces.empty());
}

// Values PCL takes silently and answers with an empty mesh (scale or samples per node 0 or NaN),
// a wrong one (a negative scale) or a default (a negative or NaN point weight) are refused.
TEST(PoissonMesh, ParametersOutsideTheirRangeAreRefusedNamingThem) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(poisson_refusal({.scale = 0}),
            "poisson_mesh: scale = 0.000000 (must be finite and >= 1)");
  EXPECT_EQ(poisson_refusal({.scale = -1.1f}),
            "poisson_mesh: scale = -1.100000 (must be finite and >= 1)");
  EXPECT_EQ(poisson_refusal({.scale = nan}), "poisson_mesh: scale = nan (must be finite and >= 1)");
  EXPECT_EQ(poisson_refusal({.samples_per_node = 0}),
            "poisson_mesh: samples_per_node = 0.000000 (must be finite and >= 1)");
  EXPECT_EQ(poisson_refusal({.samples_per_node = nan}),
            "poisson_mesh: samples_per_node = nan (must be finite and >= 1)");
  EXPECT_EQ(poisson_refusal({.point_weight = -1}),
            "poisson_mesh: point_weight = -1.000000 (must be finite and >= 0)");
  EXPECT_EQ(poisson_refusal({.point_weight = nan}),
            "poisson_mesh: point_weight = nan (must be finite and >= 0)");
  // The edges of each range are accepted.
  EXPECT_EQ(poisson_refusal({.samples_per_node = 1, .point_weight = 0, .scale = 1}), "accepted");
}

TEST(DelaunayMesh, TheTableBackExtrudesAHeightFieldIntoASolid) {
  // The top of a 6 x 4 cm block 3 cm high, seen from above: extruded to the table, it is the
  // block itself.
  std::vector<Eigen::Vector3d> top;
  Rng gen(5);
  for (int i = 0; i < 2000; ++i)
    top.emplace_back(gen.uniform(0, 0.06), gen.uniform(0, 0.04), 0.03 + gen.normal(0, 1e-4));
  Rng rng(9);
  const TriangleMesh m = delaunay_mesh(top, {.back = DelaunayBack::kTable}, rng);
  ASSERT_GT(m.faces.size(), 500u);
  check_mesh(m, "delaunay");
  EXPECT_EQ(unmatched_directed_edges(m), 0u);
  // Volume close to the block's (the hull of 500 samples loses a thin rim).
  EXPECT_NEAR(signed_volume(m), 0.06 * 0.04 * 0.03, 0.1 * 0.06 * 0.04 * 0.03);
  // Samples of the true top lie on the mesh within the noise.
  Rng s(2);
  std::vector<Eigen::Vector3d> probe;
  for (int i = 0; i < 200; ++i)
    probe.emplace_back(s.uniform(0.01, 0.05), s.uniform(0.01, 0.03), 0.03);
  for (double d : distances_to_mesh(probe, m)) EXPECT_LT(d, 5e-4);
}

TEST(DelaunayMesh, TheContourCapClosesADomeAcrossItsRim) {
  // z = h (1 - (x/a)^2) (1 - (y/b)^2) on a regular grid over [-a, a] x [-b, b], every point
  // used: the contour is the rectangle's edge at z = 0, so the cap is the flat rectangle and the
  // volume is h (4a/3) (4b/3) (up to the piecewise-linear interpolation, O(spacing^2)).
  const double a = 0.04, b = 0.03, h = 0.05;
  std::vector<Eigen::Vector3d> dome;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 30; ++j) {
      const double x = -a + 2 * a * i / 40, y = -b + 2 * b * j / 30;
      dome.emplace_back(x, y, h * (1 - x * x / (a * a)) * (1 - y * y / (b * b)));
    }
  Rng rng(3);
  const TriangleMesh m = delaunay_mesh(dome, {.samples = dome.size()}, rng);
  // Front: two triangles per grid cell; cap: a polygon of 2 (40 + 30) contour vertices, so
  // that many minus 2 triangles.
  EXPECT_EQ(m.faces.size(), 2u * 40 * 30 + 2 * (40 + 30) - 2);
  EXPECT_EQ(unmatched_directed_edges(m), 0u);
  const double volume = h * (4 * a / 3) * (4 * b / 3);
  EXPECT_NEAR(signed_volume(m), volume, 0.01 * volume);  // positive: the faces point outwards
}

TEST(DelaunayMesh, DegenerateInputsGiveAnEmptyMesh) {
  Rng rng(1);
  EXPECT_TRUE(delaunay_mesh({}, {}, rng).faces.empty());
  EXPECT_TRUE(delaunay_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, rng).faces.size() > 0);
  EXPECT_TRUE(delaunay_mesh({{0, 0, 0}, {1, 0, 0}}, {}, rng).faces.empty());
  std::vector<Eigen::Vector3d> line;  // collinear in the table projection (a vertical wall)
  for (int i = 0; i < 50; ++i) line.emplace_back(0.01 * i, 0.02 * i, 0.001 * (i % 7));
  EXPECT_TRUE(delaunay_mesh(line, {}, rng).faces.empty());
  EXPECT_THROW(delaunay_mesh(line, DelaunayParams{.edge_factor = 0}, rng), std::invalid_argument);
  line[4].z() = INFINITY;
  EXPECT_THROW(delaunay_mesh(line, {}, rng), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::shape
