#include "tabletop/maps/interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tabletop/core/rng.hpp"

namespace tabletop::maps {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Sibson coordinates are built from circumcentres in double precision (CGAL's inexact
// constructions): a linear function of magnitude ~30 is reproduced to ~1e-12.
constexpr double kLinearTolerance = 1e-9;

double plane(double x, double y) { return 2.0 * x - 3.0 * y + 1.0; }

// The four corners of [0, 10]^2 and random sites strictly inside: the hull is that square.
MatrixXd square_sites(int interior, std::uint64_t seed) {
  Rng rng(seed);
  MatrixXd p(interior + 4, 2);
  p.topRows(4) << 0, 0, 10, 0, 10, 10, 0, 10;
  for (int i = 0; i < interior; ++i) p.row(4 + i) << rng.uniform(0.1, 9.9), rng.uniform(0.1, 9.9);
  return p;
}

VectorXd plane_values(const MatrixXd& p) {
  VectorXd z(p.rows());
  for (Eigen::Index i = 0; i < p.rows(); ++i) z(i) = plane(p(i, 0), p(i, 1));
  return z;
}

MatrixXd grid_queries(double lo, double step, int n) {
  MatrixXd q(n * n, 2);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) q.row(i * n + j) << lo + step * i, lo + step * j;
  return q;
}

TEST(NaturalNeighbor, ReproducesALinearFunctionInsideTheHullAndPredictsNothingOutside) {
  const MatrixXd sites = square_sites(200, 1);
  const VectorXd z = plane_values(sites);
  // -2, -1.5, ..., 12: the hull [0, 10]^2 holds 21 x 21 of the 29 x 29 queries, 84 of them on
  // its boundary (predicted: the hull is closed).
  const MatrixXd q = grid_queries(-2.0, 0.5, 29);
  const Interpolated r = interpolate_natural_neighbor(sites, z, q);
  ASSERT_EQ(r.value.size(), static_cast<std::size_t>(q.rows()));
  ASSERT_EQ(r.predicted.size(), static_cast<std::size_t>(q.rows()));
  int predicted = 0;
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    const double x = q(i, 0), y = q(i, 1);
    const bool inside = x >= 0 && x <= 10 && y >= 0 && y <= 10;
    const auto k = static_cast<std::size_t>(i);
    EXPECT_EQ(r.predicted[k], inside ? 1 : 0) << x << ", " << y;
    if (inside) {
      EXPECT_NEAR(r.value[k], plane(x, y), kLinearTolerance) << x << ", " << y;
      ++predicted;
    } else {
      EXPECT_TRUE(std::isnan(r.value[k]));
    }
  }
  EXPECT_EQ(predicted, 21 * 21);
  EXPECT_DOUBLE_EQ(r.coverage, 441.0 / 841.0);
}

TEST(NaturalNeighbor, ReturnsTheSiteValueAtASiteAndAveragesCoincidentSites) {
  MatrixXd sites = square_sites(30, 2);
  VectorXd z = VectorXd::Zero(sites.rows());
  for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = std::sin(static_cast<double>(i));
  MatrixXd with_duplicate(sites.rows() + 1, 2);
  with_duplicate << sites, sites.row(7);
  VectorXd z_dup(z.size() + 1);
  z_dup << z, z(7) + 2.0;
  const Interpolated r = interpolate_natural_neighbor(with_duplicate, z_dup, sites.topRows(10));
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(r.predicted[static_cast<std::size_t>(i)], 1);
    EXPECT_NEAR(r.value[static_cast<std::size_t>(i)], i == 7 ? z(7) + 1.0 : z(i), kLinearTolerance);
  }
}

TEST(NaturalNeighbor, DegenerateAndNonFiniteInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  MatrixXd collinear(4, 2);
  collinear << 0, 0, 1, 1, 2, 2, 3, 3;
  const MatrixXd q = grid_queries(0.0, 1.0, 3);
  const Interpolated line = interpolate_natural_neighbor(collinear, VectorXd::Ones(4), q);
  EXPECT_EQ(line.coverage, 0.0);
  for (std::uint8_t p : line.predicted) EXPECT_EQ(p, 0);

  const Interpolated empty = interpolate_natural_neighbor(MatrixXd(0, 2), VectorXd(0), q);
  EXPECT_EQ(empty.coverage, 0.0);
  const Interpolated no_queries =
      interpolate_natural_neighbor(square_sites(5, 3), VectorXd::Ones(9), MatrixXd(0, 2));
  EXPECT_TRUE(no_queries.value.empty());
  EXPECT_TRUE(std::isnan(no_queries.coverage));

  // A NaN site is ignored (it would otherwise change the hull); a NaN query is not predicted.
  MatrixXd sites = square_sites(20, 4);
  VectorXd z = plane_values(sites);
  z(5) = nan;
  sites(6, 0) = nan;
  MatrixXd queries(2, 2);
  queries << 5, 5, nan, 5;
  const Interpolated r = interpolate_natural_neighbor(sites, z, queries);
  EXPECT_EQ(r.predicted[0], 1);
  EXPECT_NEAR(r.value[0], plane(5, 5), kLinearTolerance);
  EXPECT_EQ(r.predicted[1], 0);
  EXPECT_DOUBLE_EQ(r.coverage, 0.5);
}

TEST(Nearest, ReturnsTheValueOfTheNearestSite) {
  Rng rng(5);
  MatrixXd sites(300, 2);
  for (int i = 0; i < 300; ++i) sites.row(i) << rng.uniform(0, 10), rng.uniform(0, 3);
  VectorXd z(300);
  for (int i = 0; i < 300; ++i) z(i) = i;  // the value names the site
  MatrixXd q(502, 2);
  for (int i = 0; i < 500; ++i) q.row(i) << rng.uniform(-5, 15), rng.uniform(-5, 15);
  q.row(500) << 1e6, -1e6;
  q.row(501) << 5e12, 1.5;  // beyond 2^40 cells: the search falls back to every cell
  const Interpolated r = interpolate_nearest(sites, z, q);
  EXPECT_EQ(r.coverage, 1.0);
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    Eigen::Index best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (Eigen::Index s = 0; s < sites.rows(); ++s) {
      const double d2 = (sites.row(s) - q.row(i)).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = s;
      }
    }
    EXPECT_EQ(r.value[static_cast<std::size_t>(i)], static_cast<double>(best)) << "query " << i;
  }
}

TEST(Nearest, BreaksTiesByTheLowestIndexAndSkipsNonFiniteData) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  MatrixXd sites(4, 2);
  sites << 2, 0, 0, 0, 2, 0, 1, nan;
  VectorXd z(4);
  z << 10, 20, 30, 40;
  MatrixXd q(3, 2);
  q << 1, 0, 2, 0, nan, 1;
  const Interpolated r = interpolate_nearest(sites, z, q);
  EXPECT_EQ(r.value[0], 10.0);  // equidistant from sites 0 and 1 (and 2, coincident with 0)
  EXPECT_EQ(r.value[1], 10.0);  // sites 0 and 2 coincide
  EXPECT_EQ(r.predicted[2], 0);
  EXPECT_DOUBLE_EQ(r.coverage, 2.0 / 3.0);

  MatrixXd one(1, 2);
  one << 3, 4;
  const Interpolated single = interpolate_nearest(one, VectorXd::Constant(1, 7.0), q.topRows(2));
  EXPECT_EQ(single.value[0], 7.0);
  EXPECT_EQ(single.value[1], 7.0);
  const Interpolated none = interpolate_nearest(MatrixXd(0, 2), VectorXd(0), q);
  EXPECT_EQ(none.coverage, 0.0);
}

TEST(Trivial, ReturnsTheMeanOfTheValidDataEverywhere) {
  MatrixXd sites(4, 2);
  sites << 0, 0, 1, 0, 0, 1, 1, 1;
  VectorXd z(4);
  z << 1, 2, 3, std::numeric_limits<double>::quiet_NaN();
  const MatrixXd q = grid_queries(-5.0, 5.0, 3);
  const Interpolated r = interpolate_trivial(sites, z, q);
  EXPECT_EQ(r.coverage, 1.0);
  for (double v : r.value) EXPECT_DOUBLE_EQ(v, 2.0);
  const Interpolated none = interpolate_trivial(MatrixXd(0, 2), VectorXd(0), q);
  EXPECT_EQ(none.coverage, 0.0);
  EXPECT_TRUE(std::isnan(none.value[0]));
}

TEST(Interpolation, BadShapesThrow) {
  const MatrixXd sites = square_sites(3, 6);
  const VectorXd z = plane_values(sites);
  const MatrixXd q = grid_queries(0, 1, 2);
  EXPECT_THROW(interpolate_nearest(MatrixXd::Zero(3, 3), VectorXd::Zero(3), q),
               std::invalid_argument);
  EXPECT_THROW(interpolate_natural_neighbor(sites, VectorXd::Zero(2), q), std::invalid_argument);
  EXPECT_THROW(interpolate_trivial(sites, z, MatrixXd::Zero(2, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace tabletop::maps
