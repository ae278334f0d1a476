// The repeatability score's pieces on hand-made labels and maps.
#include "tabletop/grasp/repeatability.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tabletop::grasp {
namespace {

TEST(Repeatability, LabelsAreConnectedRegionsWithTheirMajorAxis) {
  Mask m(100, 80, 0);
  for (int y = 10; y < 20; ++y)
    for (int x = 20; x < 60; ++x) m.at(x, y) = 1;  // a 40 x 10 bar
  m.at(90, 70) = 1;                                // a single pixel
  const auto labels = grasp_labels(m);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].pixels.size(), 400u);
  // Variance of 40 evenly spaced columns: (40^2 - 1) / 12; 4 sqrt of it ~ 46.2 px.
  EXPECT_NEAR(labels[0].major_px, 4 * std::sqrt((40.0 * 40 - 1) / 12), 1e-9);
  EXPECT_EQ(labels[1].major_px, 1.0);
}

TEST(Repeatability, TermFallsWithTheNormalisedDistance) {
  Mask m(400, 100, 0);
  for (int y = 10; y < 20; ++y)
    for (int x = 20; x < 60; ++x) m.at(x, y) = 1;
  const auto labels = grasp_labels(m);
  const double major = labels[0].major_px;
  EXPECT_EQ(repeat_term({30, 15}, m, labels), 1.0);  // inside
  // Straight right of the bar's border (column 59) by 2 * major: d = 1.
  EXPECT_NEAR(repeat_term({59 + 2 * major, 15}, m, labels), std::exp(-0.5), 1e-12);
  EXPECT_NEAR(repeat_term({59 + 4 * major, 15}, m, labels), std::exp(-2.0), 1e-12);
  EXPECT_EQ(repeat_term({59 + 2 * 3.01 * major, 15}, m, labels), 0.0);  // beyond 3 sigma
  EXPECT_EQ(repeat_term({5, 5}, Mask(400, 100, 0), {}), 0.0);           // no labels
}

TEST(Repeatability, BestMaximaAreLocalPeaksBestFirst) {
  // 5 x 3 map with peaks 0.9 at (1, 1) and 0.7 at (4, 0); a plateau of ties counts once.
  const double n = NAN;
  const std::vector<double> map{0.1, 0.2, 0.1, 0.3, 0.7,  //
                                0.2, 0.9, 0.2, 0.3, 0.6,  //
                                0.1, 0.2, 0.1, n,   0.5};
  EXPECT_EQ(best_maxima(map, 5, 3, 10), (std::vector<std::size_t>{6, 4}));
  EXPECT_EQ(best_maxima(map, 5, 3, 1), (std::vector<std::size_t>{6}));
  const std::vector<double> flat(6, 0.5);
  EXPECT_EQ(best_maxima(flat, 3, 2, 10), (std::vector<std::size_t>{0}));
}

}  // namespace
}  // namespace tabletop::grasp
