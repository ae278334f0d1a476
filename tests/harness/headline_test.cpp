// The interval `summarize` gives a run's headline metric: Wilson's for a rate of 0s and 1s (as
// the studies' own tables give it), the expanded percentile bootstrap otherwise.
#include "../../src/harness/headline.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace tabletop::harness {
namespace {

// 7 of 7 views right: the bootstrap would give [1, 1]; Wilson's 95% interval is
// [7 / (7 + z^2), 1] = [0.6457, 1] (z = 1.96, computed by hand).
TEST(HeadlineSummary, ARateOfZerosAndOnesGetsTheWilsonInterval) {
  const Summary s = detail::summarize_headline(std::vector<double>(7, 1.0));
  EXPECT_DOUBLE_EQ(s.mean, 1.0);
  EXPECT_NEAR(s.ci95_low, 7.0 / (7.0 + 1.959963984540054 * 1.959963984540054), 1e-9);
  EXPECT_DOUBLE_EQ(s.ci95_high, 1.0);
  const Summary mixed = detail::summarize_headline({1, 0, 1, 1, 0, 1, 1, 1});
  EXPECT_EQ(mixed.interval, summarize({1, 0, 1, 1, 0, 1, 1, 1}, true, true).interval);
  EXPECT_DOUBLE_EQ(mixed.ci95_low, summarize({1, 0, 1, 1, 0, 1, 1, 1}, true, true).ci95_low);
}

TEST(HeadlineSummary, AnyOtherMetricGetsTheRunsTablesBootstrap) {
  const std::vector<double> x{0.91, 0.87, 1.0, 0.95, 0.0};
  const Summary s = detail::summarize_headline(x);
  const Summary bootstrap = summarize(x);
  EXPECT_EQ(s.interval, bootstrap.interval);
  EXPECT_DOUBLE_EQ(s.ci95_low, bootstrap.ci95_low);
  EXPECT_DOUBLE_EQ(s.ci95_high, bootstrap.ci95_high);
  EXPECT_EQ(s.interval, IntervalKind::kBootstrap);
  EXPECT_EQ(detail::summarize_headline({1, 0, 1}).interval, IntervalKind::kWilson);
}

}  // namespace
}  // namespace tabletop::harness
