// Shape context on known contours, the filter bank against direct correlation, patch window sums,
// and logistic regression against scikit-learn.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tabletop/grasp/filter_bank.hpp"
#include "tabletop/grasp/logistic.hpp"
#include "tabletop/grasp/shape_context.hpp"

namespace tabletop::grasp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// n points at random angles on a circle of radius r about c, with counter-clockwise tangents.
std::vector<ContourPoint> circle(int n, double r, const Eigen::Vector2d& c, double turn,
                                 std::uint64_t seed) {
  Rng rng(seed);
  std::vector<ContourPoint> pts;
  for (int i = 0; i < n; ++i) {
    const double a = rng.uniform(0, 2 * kPi) + turn;
    pts.push_back({c + r * Eigen::Vector2d(std::cos(a), std::sin(a)), a + kPi / 2});
  }
  return pts;
}

TEST(ShapeContext, EachHistogramCountsTheOtherNMinus1Points) {
  const auto pts = circle(300, 40, {100, 80}, 0, 1);
  const auto h = shape_context_histograms(pts, {});
  ASSERT_EQ(h.size(), 300u);
  for (const auto& v : h) {
    ASSERT_EQ(v.size(), 60u);
    double sum = 0;
    for (float x : v) sum += x;
    EXPECT_EQ(sum, 299.0);
  }
}

TEST(ShapeContext, IsInvariantToRotationAndScale) {
  const auto a = circle(200, 40, {100, 80}, 0, 2);
  // The same points turned by 1.234 rad (about another centre) and scaled by 2.5.
  std::vector<ContourPoint> b;
  const Eigen::Rotation2Dd rot(1.234);
  for (const auto& p : a)
    b.push_back({2.5 * (rot * (p.p - Eigen::Vector2d(100, 80))) + Eigen::Vector2d(300, 200),
                 p.tangent_rad + 1.234});
  const auto ha = shape_context_histograms(a, {});
  const auto hb = shape_context_histograms(b, {});
  int differing = 0;
  for (std::size_t i = 0; i < ha.size(); ++i)
    for (std::size_t k = 0; k < ha[i].size(); ++k) differing += ha[i][k] != hb[i][k];
  // Exact up to the rounding of points that fall within 1e-12 of a bin edge: none expected.
  EXPECT_EQ(differing, 0);
}

TEST(ShapeContext, BinsFollowTheTangentAndTheLogRadius) {
  // Point 0 at the origin with tangent +x; point 1 straight "up" in image terms (+y) at the
  // median distance: angle pi/2 from the tangent -> bin 3 of 12; radius 1 in log space between
  // 1/8 and 2 -> (ln 1 - ln 1/8) / (ln 2 - ln 1/8) * 5 = 3.75 -> ring 3.
  std::vector<ContourPoint> pts{{{0, 0}, 0.0}, {{0, 10}, 0.0}};
  const auto h = shape_context_histograms(pts, {});
  EXPECT_EQ(h[0][3 * 5 + 3], 1.0f);
  // From point 1 the vector points to -y: angle 3 pi / 2 -> bin 9.
  EXPECT_EQ(h[1][9 * 5 + 3], 1.0f);
  EXPECT_THROW(shape_context_histograms(pts, {.angle_bins = 0}), std::invalid_argument);
  EXPECT_THROW(shape_context_histograms(pts, {.r_inner = 2.0, .r_outer = 1.0}),
               std::invalid_argument);
}

RgbImage disc_image(int w, int h, double cx, double cy, double r, Mask* mask) {
  RgbImage im{w, h, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(w) * h, 30)};
  *mask = Mask(w, h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (std::hypot(x - cx, y - cy) <= r) {
        for (int k = 0; k < 3; ++k) im.rgb[im.index(x, y) + k] = 220;
        mask->at(x, y) = 1;
      }
  return im;
}

TEST(ObjectContour, PointsLieOnTheDiscsRimWithTangentialDirections) {
  Mask mask;
  const RgbImage im = disc_image(120, 100, 60.3, 50.7, 30, &mask);
  Rng rng(3);
  const auto pts = object_contour(im, mask, {}, rng);
  ASSERT_GT(pts.size(), 100u);
  double mean_cos = 0;
  for (const auto& p : pts) {
    const Eigen::Vector2d d = p.p - Eigen::Vector2d(60.3, 50.7);
    EXPECT_NEAR(d.norm(), 30, 1.6);
    // The tangent is perpendicular to the radius: within 17.5 degrees at every point of this
    // aliased (rasterised, unsmoothed) disc, and within a few degrees on average.
    const double c = std::abs(std::cos(p.tangent_rad - std::atan2(d.y(), d.x())));
    EXPECT_LT(c, 0.3);
    mean_cos += c / static_cast<double>(pts.size());
  }
  EXPECT_LT(mean_cos, 0.1);
  Mask empty(120, 100, 0);
  EXPECT_TRUE(object_contour(im, empty, {}, rng).empty());
  Mask wrong(100, 100, 1);
  EXPECT_THROW(object_contour(im, wrong, {}, rng), std::invalid_argument);
}

TEST(ShapeContextPatches, SumsTheHistogramsOfThePointsInEachWindow) {
  std::vector<ContourPoint> pts{{{5, 5}, 0}, {{15, 5}, 0}, {{25, 25}, 0}};
  const std::vector<std::vector<float>> h(3, std::vector<float>(60, 1.0f));
  const PatchFeatures f = shape_context_patches(pts, h, 40, 30, {});
  EXPECT_EQ(f.cols, 4);
  EXPECT_EQ(f.rows, 3);
  EXPECT_EQ(f.dim, 180);
  EXPECT_EQ(f.at(0, 0)[0], 1.0f);    // window radius 0: its own point
  EXPECT_EQ(f.at(0, 0)[60], 2.0f);   // radius 1: the points of (0,0) and (1,0)
  EXPECT_EQ(f.at(0, 0)[120], 3.0f);  // radius 2: all three
  EXPECT_EQ(f.at(3, 2)[0], 0.0f);
  EXPECT_EQ(f.at(3, 2)[60], 1.0f);  // (2,2) is its neighbour
}

TEST(FilterBank, LawsMasksAreTheOuterProducts) {
  const auto& f = saxena_filters();
  ASSERT_EQ(f.size(), 17u);
  EXPECT_EQ(f[0].name, "L3L3");
  EXPECT_EQ(f[0].taps, (std::vector<double>{1, 2, 1, 2, 4, 2, 1, 2, 1}));
  EXPECT_EQ(f[1].name, "L3E3");
  EXPECT_EQ(f[1].taps, (std::vector<double>{-1, 0, 1, -2, 0, 2, -1, 0, 1}));
  EXPECT_EQ(f[8].name, "S3S3");
  EXPECT_EQ(f[8].taps, (std::vector<double>{1, -2, 1, -2, 4, -2, 1, -2, 1}));
  // Edge filters: zero sum, unit absolute sum, each the 0-degree one turned.
  for (int k = 9; k < 15; ++k) {
    double s = 0, a = 0;
    for (double t : f[static_cast<std::size_t>(k)].taps) s += t, a += std::abs(t);
    EXPECT_NEAR(s, 0, 1e-12);
    EXPECT_NEAR(a, 1, 1e-12);
  }
  const auto& e0 = f[9].taps;
  const auto& e90 = f[12].taps;
  for (int v = 0; v < 5; ++v)
    for (int u = 0; u < 5; ++u)
      EXPECT_NEAR(e90[static_cast<std::size_t>(u * 5 + v)], e0[static_cast<std::size_t>(v * 5 + u)],
                  1e-15);
  EXPECT_EQ(f[15].channel, 1);
  EXPECT_EQ(f[16].channel, 2);
}

TEST(FilterBank, ResponsesAndEnergiesMatchDirectCorrelation) {
  RgbImage im{23, 21, {}};
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 23; ++x)
      for (int k = 0; k < 3; ++k)
        im.rgb.push_back(static_cast<std::uint8_t>((37 * x + 11 * y * y + 53 * k + x * y) % 256));
  const auto ch = ycbcr(im);
  const auto& filters = saxena_filters();
  // Direct correlation with the border replicated.
  auto direct = [&](const GrayImage& c, const Filter& f, int x, int y) {
    const int h = f.size / 2;
    double s = 0;
    for (int v = -h; v <= h; ++v)
      for (int u = -h; u <= h; ++u) {
        const int xx = std::clamp(x + u, 0, c.width - 1), yy = std::clamp(y + v, 0, c.height - 1);
        s += f.taps[static_cast<std::size_t>((v + h) * f.size + u + h)] * c.at(xx, yy);
      }
    return s;
  };
  for (const auto& f : filters) {
    const GrayImage r = filter_response(ch[static_cast<std::size_t>(f.channel)], f);
    for (int y = 0; y < 21; ++y)
      for (int x = 0; x < 23; ++x)
        ASSERT_NEAR(r.at(x, y), direct(ch[static_cast<std::size_t>(f.channel)], f, x, y), 2e-3)
            << f.name << " at " << x << ", " << y;
  }
  // Patch energies: patch (1, 0) of 10 px, window radius 0, filter E3E3 (index 4).
  const PatchFeatures pf = filter_bank_patches(im, {});
  ASSERT_EQ(pf.dim, 17 * 2 * 3);
  ASSERT_EQ(pf.cols, 2);
  ASSERT_EQ(pf.rows, 2);
  double abs_sum = 0, sq_sum = 0;
  for (int y = 0; y < 10; ++y)
    for (int x = 10; x < 20; ++x) {
      const double v = direct(ch[0], filters[4], x, y);
      abs_sum += std::abs(v), sq_sum += v * v;
    }
  EXPECT_NEAR(pf.at(1, 0)[8], abs_sum, 1e-3 * abs_sum);
  EXPECT_NEAR(pf.at(1, 0)[9], sq_sum, 1e-3 * sq_sum);
}

// Reference: sklearn 1.2.1 LogisticRegression(C=C, solver="newton-cholesky", tol=1e-14) on this
// fixture, whose gradient there is 1e-16 (lbfgs stops with a gradient of 6e-5, 2e-6 away);
// tests/reference/make_logistic_reference.py prints the numbers.
TEST(Logistic, MatchesScikitLearn) {
  const int n = 40, d = 3;
  Eigen::MatrixXd x(n, d);
  std::vector<int> y(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) x(i, j) = std::sin(1.3 * i + 0.7 * j) + 0.1 * j;
    y[static_cast<std::size_t>(i)] =
        x(i, 0) + 0.5 * x(i, 1) - 0.3 * x(i, 2) + 0.4 * std::sin(3.1 * i) > 0 ? 1 : 0;
  }
  struct Ref {
    double c, w0, w1, w2, b, p0;
  };
  for (const Ref& r : {Ref{1.0, 2.060559058392269, 1.1797838441967783, -0.2558621465555351,
                           -0.13655914361081678, 0.6078169679579312},
                       Ref{0.1, 0.6889823743099026, 0.4898076080904237, 0.06026867033102451,
                           -0.08175725324102426, 0.5876385339048976}}) {
    const LogisticModel m = fit_logistic(x, y, {.c = r.c});
    EXPECT_TRUE(m.converged);
    EXPECT_NEAR(m.w(0), r.w0, 1e-6);
    EXPECT_NEAR(m.w(1), r.w1, 1e-6);
    EXPECT_NEAR(m.w(2), r.w2, 1e-6);
    EXPECT_NEAR(m.b, r.b, 1e-6);
    EXPECT_NEAR(m.probability(x.row(0).transpose()), r.p0, 1e-6);
  }
}

TEST(Logistic, RejectsBadInput) {
  Eigen::MatrixXd x(2, 1);
  x << 1, 2;
  EXPECT_THROW(fit_logistic(x, {0}, {}), std::invalid_argument);
  EXPECT_THROW(fit_logistic(x, {0, 2}, {}), std::invalid_argument);
  EXPECT_THROW(fit_logistic(x, {0, 1}, {.c = 0}), std::invalid_argument);
  EXPECT_THROW(fit_logistic(Eigen::MatrixXd(0, 1), {}, {}), std::invalid_argument);
  const LogisticModel one = fit_logistic(x, {1, 1}, {});  // one class: finite
  EXPECT_TRUE(std::isfinite(one.b));
}

}  // namespace
}  // namespace tabletop::grasp
