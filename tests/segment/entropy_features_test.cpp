#include "tabletop/segment/entropy_features.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop::segment {
namespace {

// Points uniformly inside a box of the given size standing at `center_xy` with yaw `yaw`.
std::vector<Eigen::Vector3f> box_points(const Eigen::Vector3d& size,
                                        const Eigen::Vector2d& center_xy, double yaw, int n,
                                        Rng& rng) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Eigen::Vector3f> out;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d local(rng.uniform(-0.5, 0.5) * size.x(),
                                rng.uniform(-0.5, 0.5) * size.y(),
                                rng.uniform(0.0, 1.0) * size.z());
    const Eigen::Vector3d p = r * local + Eigen::Vector3d(center_xy.x(), center_xy.y(), 0);
    out.push_back(p.cast<float>());
  }
  return out;
}

std::vector<Rgb> colours(int n, Rgb c) { return std::vector<Rgb>(n, c); }

TEST(Entropy, UniformHistogramIsOneAndSingleBinIsZero) {
  EXPECT_NEAR(normalized_entropy({3, 3, 3, 3, 3}), 1.0, 1e-15);
  EXPECT_NEAR(normalized_entropy(std::vector<double>(30, 0.5)), 1.0, 1e-15);
  EXPECT_EQ(normalized_entropy({0, 0, 7, 0}), 0.0);
  // Two equal bins of four: ln 2 / ln 4 = 1/2.
  EXPECT_NEAR(normalized_entropy({1, 0, 1, 0}), 0.5, 1e-15);
}

TEST(Entropy, InvalidHistogramsThrow) {
  EXPECT_THROW(normalized_entropy({1}), DataError);
  EXPECT_THROW(normalized_entropy({0, 0, 0}), DataError);
  EXPECT_THROW(normalized_entropy({1, -1}), DataError);
  EXPECT_THROW(normalized_entropy({1, NAN}), DataError);
}

TEST(Entropy, HueOfPrimaryColours) {
  EXPECT_DOUBLE_EQ(hue_degrees({255, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(hue_degrees({255, 255, 0}), 60.0);
  EXPECT_DOUBLE_EQ(hue_degrees({0, 255, 0}), 120.0);
  EXPECT_DOUBLE_EQ(hue_degrees({0, 255, 255}), 180.0);
  EXPECT_DOUBLE_EQ(hue_degrees({0, 0, 255}), 240.0);
  EXPECT_DOUBLE_EQ(hue_degrees({255, 0, 255}), 300.0);
  EXPECT_DOUBLE_EQ(hue_degrees({128, 128, 128}), 0.0);
  // Just below red on the far side of the circle.
  const double h = hue_degrees({255, 0, 1});
  EXPECT_GT(h, 359.0);
  EXPECT_LT(h, 360.0);
}

TEST(Entropy, BoxAxesOfARotatedBoxAreItsTrueAxes) {
  Rng rng(5);
  const double yaw = 0.7;
  const std::vector<Eigen::Vector3f> pts =
      box_points({0.20, 0.08, 0.10}, {0.4, 0.3}, yaw, 4000, rng);
  const OrientedBox box = table_aligned_box(pts);
  EXPECT_NEAR(box.axes.col(0).x(), std::cos(yaw), 2e-3);
  EXPECT_NEAR(box.axes.col(0).y(), std::sin(yaw), 2e-3);
  EXPECT_NEAR(box.axes.col(1).x(), -std::sin(yaw), 2e-3);
  EXPECT_NEAR(box.axes.col(1).y(), std::cos(yaw), 2e-3);
  EXPECT_EQ(box.axes.col(2), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(box.axes.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(box.extent_m.x(), 0.20, 2e-3);
  EXPECT_NEAR(box.extent_m.y(), 0.08, 2e-3);
  EXPECT_NEAR(box.extent_m.z(), 0.10, 2e-3);
  EXPECT_NEAR(box.center.x(), 0.4, 2e-3);
  EXPECT_NEAR(box.center.y(), 0.3, 2e-3);
  EXPECT_NEAR(box.center.z(), 0.05, 2e-3);
}

TEST(Entropy, FeaturesAreInvariantToARotationAboutTheTableNormal) {
  Rng rng(9);
  std::vector<Eigen::Vector3f> pts = box_points({0.12, 0.05, 0.15}, {0.3, 0.5}, 0.2, 1500, rng);
  std::vector<Eigen::Vector3f> more = box_points({0.06, 0.06, 0.08}, {0.38, 0.52}, 1.1, 700, rng);
  pts.insert(pts.end(), more.begin(), more.end());
  std::vector<Rgb> cols;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    cols.push_back({static_cast<std::uint8_t>(rng.uniform_index(256)),
                    static_cast<std::uint8_t>(rng.uniform_index(256)), 40});
  }
  const EntropyFeatures a = entropy_features(pts, cols, EntropyParams{});
  for (double theta : {0.5, 1.9, -2.4}) {
    const Eigen::Matrix3f r =
        Eigen::AngleAxisf(static_cast<float>(theta), Eigen::Vector3f::UnitZ()).toRotationMatrix();
    std::vector<Eigen::Vector3f> turned;
    for (const Eigen::Vector3f& p : pts) turned.push_back(r * p + Eigen::Vector3f(0.1f, -0.2f, 0));
    const EntropyFeatures b = entropy_features(turned, cols, EntropyParams{});
    for (Feature f : all_features()) {
      EXPECT_NEAR(a[f], b[f], 1e-6) << feature_name(f) << " after a turn of " << theta;
    }
  }
}

TEST(Entropy, AMergedSegmentFillsMoreOfTheFixedGridThanEitherObject) {
  Rng rng(3);
  const std::vector<Eigen::Vector3f> a =
      box_points({0.08, 0.06, 0.12}, {0.30, 0.30}, 0.0, 1500, rng);
  const std::vector<Eigen::Vector3f> b =
      box_points({0.08, 0.06, 0.12}, {0.38, 0.30}, 0.0, 1500, rng);
  std::vector<Eigen::Vector3f> both = a;
  both.insert(both.end(), b.begin(), b.end());
  const EntropyParams p;
  const EntropyFeatures fa = entropy_features(a, colours(1500, {200, 20, 20}), p);
  std::vector<Rgb> cb = colours(1500, {200, 20, 20});
  const std::vector<Rgb> blue = colours(1500, {20, 20, 200});
  cb.insert(cb.end(), blue.begin(), blue.end());
  const EntropyFeatures fab = entropy_features(both, cb, p);
  EXPECT_GT(fab[Feature::kGridVoxels], fa[Feature::kGridVoxels]);
  EXPECT_GT(fab[Feature::kGridX], fa[Feature::kGridX]);
  EXPECT_EQ(fa[Feature::kHue], 0.0);  // one colour: one hue bin
  EXPECT_NEAR(fab[Feature::kHue], std::log(2.0) / std::log(30.0), 1e-12);
  for (Feature f : all_features()) {
    EXPECT_GE(fab[f], 0.0);
    EXPECT_LE(fab[f], 1.0);
  }
}

TEST(Entropy, CombinedVectorIsEquation52) {
  const std::vector<Feature> c = combined_features();
  ASSERT_EQ(c.size(), 7u);
  EXPECT_STREQ(feature_name(c[0]), "hue");
  EXPECT_STREQ(feature_name(c[1]), "grid_voxels");
  EXPECT_STREQ(feature_name(c[2]), "bb_voxels");
  EXPECT_STREQ(feature_name(c[6]), "bb_y");
}

TEST(Entropy, BadInputThrows) {
  const std::vector<Eigen::Vector3f> pts = {{0, 0, 0}, {0.1f, 0, 0}};
  EXPECT_THROW(entropy_features(pts, colours(1, {}), EntropyParams{}), DataError);
  EXPECT_THROW(entropy_features({}, {}, EntropyParams{}), DataError);
  std::vector<Eigen::Vector3f> bad = pts;
  bad[1].x() = NAN;
  EXPECT_THROW(entropy_features(bad, colours(2, {}), EntropyParams{}), DataError);
  EntropyParams p;
  p.grid_size_m = 0.405;  // not a whole number of 1 cm cells
  EXPECT_THROW(entropy_features(pts, colours(2, {}), p), DataError);
  p = EntropyParams{};
  p.hue_bins = 1;
  EXPECT_THROW(validate(p), DataError);
}

TEST(Entropy, DegenerateSegmentsAreFinite) {
  // A single point, and points on a vertical line (zero footprint).
  const EntropyFeatures one = entropy_features({{0.1f, 0.2f, 0.05f}}, colours(1, {9, 9, 9}), {});
  for (Feature f : all_features()) EXPECT_EQ(one[f], 0.0) << feature_name(f);
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 10; ++i) line.push_back({0.1f, 0.2f, 0.01f * i});
  const EntropyFeatures l = entropy_features(line, colours(10, {9, 9, 9}), {});
  EXPECT_EQ(l[Feature::kBbX], 0.0);
  EXPECT_NEAR(l[Feature::kBbZ], 1.0, 1e-12);  // 10 points in 10 slices
}

}  // namespace
}  // namespace tabletop::segment
