#include "tabletop/segment/resegment.hpp"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop::segment {
namespace {

struct TwoBlobs {
  std::vector<Eigen::Vector3f> points;
  std::vector<Rgb> colours;
  std::vector<int> truth;
};

// Two touching blocks of points side by side along x, with distinct noisy colours.
TwoBlobs two_blobs(Rng& rng, bool same_colour) {
  TwoBlobs b;
  for (int label = 0; label < 2; ++label) {
    for (int i = 0; i < 600; ++i) {
      const double x = rng.uniform(0, 0.05) + 0.05 * label;
      b.points.push_back(
          Eigen::Vector3d(x, rng.uniform(0, 0.05), rng.uniform(0, 0.08)).cast<float>());
      const int base = same_colour ? 150 : (label == 0 ? 200 : 40);
      auto noisy = [&](int v) {
        return static_cast<std::uint8_t>(
            std::clamp(v + static_cast<int>(rng.normal() * 8), 0, 255));
      };
      b.colours.push_back({noisy(base), noisy(100), noisy(same_colour ? 100 : 240 - base)});
      b.truth.push_back(label);
    }
  }
  return b;
}

int agreement(const std::vector<int>& a, const std::vector<int>& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] == b[i];
  return n;
}

TEST(Resegment, DistinctColoursRecoverTheTrueLabels) {
  Rng rng(31);
  const TwoBlobs b = two_blobs(rng, false);
  // A poor start: the split a third of the way along x.
  std::vector<int> init;
  for (const Eigen::Vector3f& p : b.points) init.push_back(p.x() < 0.033f ? 0 : 1);
  const ResegmentResult r = resegment(b.points, b.colours, init, 2, ResegmentParams{});
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(agreement(r.labels, b.truth), static_cast<int>(b.truth.size()));
  EXPECT_LE(r.iterations, ResegmentParams{}.max_iterations);
  ASSERT_EQ(r.energy.size(), static_cast<std::size_t>(r.iterations));
}

TEST(Resegment, ThreeLabelsByAlphaExpansion) {
  Rng rng(37);
  TwoBlobs b = two_blobs(rng, false);
  // A third blob of green points on top of the first.
  for (int i = 0; i < 600; ++i) {
    b.points.push_back(
        Eigen::Vector3d(rng.uniform(0, 0.05), rng.uniform(0, 0.05), 0.08 + rng.uniform(0, 0.06))
            .cast<float>());
    b.colours.push_back({20, static_cast<std::uint8_t>(220 + rng.uniform_index(20)), 30});
    b.truth.push_back(2);
  }
  std::vector<int> init;
  for (const Eigen::Vector3f& p : b.points)
    init.push_back(p.z() > 0.1f ? 2 : (p.x() < 0.05f ? 0 : 1));
  const ResegmentResult r = resegment(b.points, b.colours, init, 3, ResegmentParams{});
  EXPECT_TRUE(r.converged);
  EXPECT_GE(agreement(r.labels, b.truth), static_cast<int>(0.99 * b.truth.size()));
}

TEST(Resegment, IsReproducible) {
  Rng rng(41);
  const TwoBlobs b = two_blobs(rng, true);
  std::vector<int> init;
  for (const Eigen::Vector3f& p : b.points) init.push_back(p.x() < 0.05f ? 0 : 1);
  const ResegmentResult a = resegment(b.points, b.colours, init, 2, ResegmentParams{});
  const ResegmentResult c = resegment(b.points, b.colours, init, 2, ResegmentParams{});
  EXPECT_EQ(a.labels, c.labels);
  EXPECT_EQ(a.energy, c.energy);
}

TEST(Resegment, KnnGraphMatchesBruteForce) {
  Rng rng(43);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 80; ++i) {
    pts.push_back(Eigen::Vector3d(rng.uniform(), rng.uniform(), rng.uniform()).cast<float>());
  }
  const int k = 4;
  std::vector<std::pair<int, int>> expected;
  for (int i = 0; i < 80; ++i) {
    std::vector<std::pair<float, int>> d;
    for (int j = 0; j < 80; ++j) {
      if (j != i) d.emplace_back((pts[i] - pts[j]).squaredNorm(), j);
    }
    std::sort(d.begin(), d.end());
    for (int m = 0; m < k; ++m)
      expected.emplace_back(std::min(i, d[m].second), std::max(i, d[m].second));
  }
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  EXPECT_EQ(knn_graph(pts, k), expected);
}

TEST(Resegment, BadInputThrows) {
  const std::vector<Eigen::Vector3f> pts = {{0, 0, 0}, {1, 0, 0}};
  const std::vector<Rgb> cols(2);
  EXPECT_THROW(resegment(pts, cols, {0, 2}, 2, {}), DataError);
  EXPECT_THROW(resegment(pts, cols, {0}, 2, {}), DataError);
  ResegmentParams p;
  p.smoothness = -1;
  EXPECT_THROW(resegment(pts, cols, {0, 1}, 2, p), DataError);
  std::vector<Eigen::Vector3f> bad = pts;
  bad[0].y() = NAN;
  EXPECT_THROW(resegment(bad, cols, {0, 1}, 2, {}), DataError);
}

}  // namespace
}  // namespace tabletop::segment
