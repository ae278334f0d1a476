#include "tabletop/core/stats.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "tabletop/core/rng.hpp"

namespace tabletop {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Sums of a handful of doubles: a few ulps of values of order 1.
constexpr double kArithmeticTolerance = 1e-12;
// SciPy 1.10's t.ppf is not at machine precision: at df = 5 its quantile is 3.8e-10 relative
// above the root of the closed-form CDF (checked below, where Boost is exact to 1e-15). 1e-9
// relative is the accuracy of that reference, not of the code under test.
constexpr double kQuantileTolerance = 1e-9;
// The closed-form CDF of Student's t with 5 degrees of freedom at Boost's quantile.
constexpr double kClosedFormTolerance = 1e-14;
// A t-interval half-width of order 2 built from such a quantile: 1e-10 relative, with margin.
constexpr double kIntervalTolerance = 1e-9;
// Exact p-values are sums of multiples of 2^-n (n <= 30) that doubles hold exactly; 1e-12 only
// absorbs a different summation order.
constexpr double kExactPTolerance = 1e-12;
// For ties SciPy (method "approx") uses the normal approximation with the tie-corrected variance
// and no continuity correction, while ours is the exact permutation p-value. For the fixture's
// 14 non-zero differences they differ by ~1e-3 (0.05945 exact vs 0.05847); 0.02 still fails a
// one-sided p, a missing factor 2 or a wrong tail.
constexpr double kApproxPTolerance = 0.02;
// AUCs are ratios of integer counts (halves for ties) computed from exact mid-rank sums.
constexpr double kAucTolerance = 1e-12;

nlohmann::json load_fixture(const std::string& name) {
  std::ifstream in(std::string(TABLETOP_TEST_DATA_DIR) + "/" + name);
  EXPECT_TRUE(in.good()) << "missing tests/data/" << name;
  return nlohmann::json::parse(in);
}

// Exact two-sided Wilcoxon p-value by brute force: mid-ranks counted directly and all 2^n sign
// assignments enumerated. An oracle independent of the library's dynamic programming.
double brute_force_wilcoxon_p(const std::vector<double>& d_all, double* w_plus) {
  std::vector<double> d;
  for (double x : d_all)
    if (x != 0) d.push_back(x);
  const std::size_t n = d.size();
  std::vector<double> rank(n);
  for (std::size_t i = 0; i < n; ++i) {
    double less = 0, equal = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (std::fabs(d[j]) < std::fabs(d[i])) less += 1;
      if (std::fabs(d[j]) == std::fabs(d[i])) equal += 1;
    }
    rank[i] = less + 0.5 * (equal + 1);
  }
  double w = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (d[i] > 0) w += rank[i];
  *w_plus = w;
  std::uint64_t lower = 0, upper = 0;
  const std::uint64_t assignments = std::uint64_t{1} << n;
  for (std::uint64_t mask = 0; mask < assignments; ++mask) {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i)
      if ((mask >> i) & 1) s += rank[i];
    if (s <= w) ++lower;
    if (s >= w) ++upper;
  }
  const double tail =
      static_cast<double>(std::min(lower, upper)) / static_cast<double>(assignments);
  return std::min(1.0, 2.0 * tail);
}

TEST(SummarizeTest, MeanSampleStdMedianAndTInterval) {
  const nlohmann::json fixture = load_fixture("wilcoxon_fixture.json");
  double t3 = kNaN;
  for (const auto& row : fixture["t975"])
    if (row["df"].get<int>() == 3) t3 = row["q"].get<double>();
  ASSERT_FALSE(std::isnan(t3));
  const Summary s = summarize({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.n, 4u);
  EXPECT_NEAR(s.mean, 2.5, kArithmeticTolerance);
  // Sample variance (n - 1 denominator): (2.25 + 0.25 + 0.25 + 2.25) / 3 = 5 / 3.
  EXPECT_NEAR(s.stddev, std::sqrt(5.0 / 3.0), kArithmeticTolerance);
  const double half = t3 * std::sqrt(5.0 / 3.0) / 2.0;
  const Interval t = student_t_interval({4.0, 1.0, 3.0, 2.0});
  EXPECT_NEAR(t.low, 2.5 - half, kIntervalTolerance);
  EXPECT_NEAR(t.high, 2.5 + half, kIntervalTolerance);
  // The summary's own interval is the bootstrap one, inside the values' range.
  EXPECT_EQ(s.interval, IntervalKind::kBootstrap);
  EXPECT_GE(s.ci95_low, 1.0);
  EXPECT_LE(s.ci95_high, 4.0);
  EXPECT_EQ(s.median, 2.5);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 4.0);
  EXPECT_EQ(summarize({5.0, 1.0, 3.0}).median, 3.0);
}

TEST(MeanInterval, TwoValuesGiveExactlyTheirRange) {
  // The bootstrap means of {a, b} are a, (a + b) / 2 and b; the widened tails (t with 1 degree
  // of freedom) reach past the 1/4 probability of each end.
  IntervalKind kind{};
  const Interval ci = mean_interval({0.9, 0.4}, &kind);
  EXPECT_EQ(kind, IntervalKind::kBootstrap);
  EXPECT_EQ(ci.low, 0.4);
  EXPECT_EQ(ci.high, 0.9);
}

TEST(MeanInterval, ThreeValuesUseTheExactBootstrapDistribution) {
  // n = 3: the 27 resample means, sorted, start 0.2, 0.3 (0.2 + 0.2 + 0.5) and end
  // (0.9 + 0.9 + 0.5) / 3 = 0.7667, 0.9; the tail probability Phi(-sqrt(3/2) t_{0.975,2}) =
  // Phi(-5.27) = 6.8e-8 puts each bound 26 * 6.8e-8 of the way from the extreme to its
  // neighbour.
  const Interval ci = mean_interval({0.5, 0.2, 0.9});
  EXPECT_GT(ci.low, 0.2);
  EXPECT_LT(ci.low, 0.2 + 1e-6);
  EXPECT_LT(ci.high, 0.9);
  EXPECT_GT(ci.high, 0.9 - 1e-6);
}

TEST(MeanInterval, AProportionGetsTheWilsonInterval) {
  IntervalKind kind{};
  const Interval ci = mean_interval({1, 0, 1, 1, 1, 1, 0, 1}, &kind, /*proportion=*/true);
  const Interval w = wilson_interval(6, 8);
  EXPECT_EQ(kind, IntervalKind::kWilson);
  EXPECT_EQ(ci.low, w.low);
  EXPECT_EQ(ci.high, w.high);
  // Three successes of three: the Wilson interval is not the degenerate [1, 1].
  EXPECT_EQ(mean_interval({1, 1, 1}, nullptr, true).high, 1.0);
  EXPECT_LT(mean_interval({1, 1, 1}, nullptr, true).low, 0.5);
  EXPECT_THROW(mean_interval({1, 0.5}, nullptr, true), std::invalid_argument);
}

TEST(MeanInterval, HoldsTheMeanEvenForEqualValues) {
  // Five equal AUCs (a transfer's fixed test set): every resample's mean is the mean, to the
  // last bit, and so is the interval.
  const std::vector<double> v(5, 0.9868852459016393);
  const Summary s = summarize(v);
  EXPECT_LE(s.ci95_low, s.mean);
  EXPECT_GE(s.ci95_high, s.mean);
  EXPECT_EQ(s.ci95_high - s.ci95_low, 0.0);
}

TEST(MeanInterval, CountsThatHappenToBeZeroOrOneAreNoProportion) {
  // Questions asked per scene, all 0: the mean is 0 and so is every resample's.
  IntervalKind kind{};
  const Interval ci = mean_interval({0, 0, 0, 0}, &kind);
  EXPECT_EQ(kind, IntervalKind::kBootstrap);
  EXPECT_EQ(ci.low, 0.0);
  EXPECT_EQ(ci.high, 0.0);
}

TEST(MeanInterval, StaysInsideTheRangeWhereTheTIntervalLeavesIt) {
  // Three AUCs near 1 (the report's 1.004 case) and two small distances.
  const std::vector<double> aucs = {0.995, 0.93, 1.0};
  EXPECT_GT(student_t_interval(aucs).high, 1.0);
  EXPECT_LE(mean_interval(aucs).high, 1.0);
  const std::vector<double> mm = {2.0, 30.0};
  EXPECT_LT(student_t_interval(mm).low, 0.0);
  EXPECT_EQ(mean_interval(mm).low, 2.0);
}

TEST(MeanInterval, AgreesWithTheTIntervalForManyNormalValues) {
  // For 400 normal values both are about mean +- 1.97 sd / sqrt(n); the bootstrap's 4,000
  // resamples estimate a 2.5% quantile to within about 3% of the half width.
  Rng rng(7);  // deliberate-seed: a fixed sample
  std::vector<double> v;
  for (int i = 0; i < 400; ++i) v.push_back(rng.normal(10.0, 2.0));
  const Interval t = student_t_interval(v), b = mean_interval(v);
  const double half = 0.5 * (t.high - t.low);
  EXPECT_NEAR(b.low, t.low, 0.05 * half);
  EXPECT_NEAR(b.high, t.high, 0.05 * half);
}

TEST(MeanInterval, CoversTheTrueMeanAboutNinetyFivePercentAtTenValues) {
  // 2,000 samples of 10 uniform values: the expanded percentile interval's coverage of 0.5
  // is close to its nominal 95%: 0.949 in an independent NumPy/SciPy simulation of the same
  // design, where the plain percentile interval covers 0.903. 0.93-0.97 is about four binomial
  // standard errors (0.0049) around 0.95.
  Rng rng(11);  // deliberate-seed: a fixed simulation
  int covered = 0;
  constexpr int kSamples = 2000;
  for (int s = 0; s < kSamples; ++s) {
    std::vector<double> v;
    for (int i = 0; i < 10; ++i) v.push_back(rng.uniform());
    const Interval ci = mean_interval(v);
    covered += ci.low <= 0.5 && 0.5 <= ci.high;
  }
  const double coverage = static_cast<double>(covered) / kSamples;
  EXPECT_GT(coverage, 0.93);
  EXPECT_LT(coverage, 0.97);
}

TEST(SummarizeTest, NaNEntriesAreIgnored) {
  const Summary with_nan = summarize({kNaN, 4.0, 1.0, kNaN, 3.0, 2.0});
  const Summary without = summarize({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(with_nan.n, 4u);
  EXPECT_EQ(with_nan.mean, without.mean);
  EXPECT_EQ(with_nan.stddev, without.stddev);
  EXPECT_EQ(with_nan.ci95_low, without.ci95_low);
  EXPECT_EQ(with_nan.median, without.median);
  EXPECT_EQ(with_nan.min, 1.0);
  EXPECT_EQ(with_nan.max, 4.0);
}

TEST(SummarizeTest, SingleValueHasNoIntervalAndEmptyIsAllNaN) {
  const Summary one = summarize({7.0, kNaN});
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.mean, 7.0);
  EXPECT_EQ(one.median, 7.0);
  EXPECT_TRUE(std::isnan(one.stddev));
  EXPECT_TRUE(std::isnan(one.ci95_low));
  EXPECT_TRUE(std::isnan(one.ci95_high));
  const Summary none = summarize({kNaN});
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.median));
  EXPECT_TRUE(std::isnan(none.ci95_low));
}

TEST(StudentTTest, MatchesScipyQuantiles) {
  const nlohmann::json fixture = load_fixture("wilcoxon_fixture.json");
  ASSERT_FALSE(fixture["t975"].empty());
  for (const auto& row : fixture["t975"]) {
    const double df = row["df"].get<double>();
    const double q = row["q"].get<double>();
    EXPECT_NEAR(student_t_975(df), q, kQuantileTolerance * q) << "df " << df;
  }
  EXPECT_TRUE(std::isnan(student_t_975(0.0)));
}

TEST(StudentTTest, QuantileInvertsTheClosedFormCdfAtFiveDegreesOfFreedom) {
  // F(t) = 1/2 + (th + sin th cos th (1 + 2/3 cos^2 th)) / pi with th = atan(t / sqrt(5)).
  const double q = student_t_975(5.0);
  const double th = std::atan(q / std::sqrt(5.0));
  const double c = std::cos(th);
  const double cdf = 0.5 + (th + std::sin(th) * c * (1.0 + 2.0 / 3.0 * c * c)) / M_PI;
  EXPECT_NEAR(cdf, 0.975, kClosedFormTolerance);
}

TEST(WilcoxonTest, MatchesScipyOnEveryFixtureCase) {
  const nlohmann::json fixture = load_fixture("wilcoxon_fixture.json");
  ASSERT_FALSE(fixture["cases"].empty());
  for (const auto& c : fixture["cases"]) {
    const std::string name = c["name"].get<std::string>();
    const std::vector<double> d = c["d"].get<std::vector<double>>();
    // a - b = d exactly when b is zero.
    const PairedTest t = wilcoxon_signed_rank(d, std::vector<double>(d.size(), 0.0));
    EXPECT_EQ(t.n, c["n_nonzero"].get<std::size_t>()) << name;
    EXPECT_EQ(t.n + t.n_zero, c["n"].get<std::size_t>()) << name;
    EXPECT_EQ(t.wins_a, static_cast<std::size_t>(
                            std::count_if(d.begin(), d.end(), [](double x) { return x > 0; })))
        << name;
    // W+ is a sum of (mid-)ranks: a multiple of 1/2, exact in both implementations.
    EXPECT_EQ(t.statistic, c["w_plus"].get<double>()) << name;
    const double scipy_p = c["pvalue"].get<double>();
    if (c["method"].get<std::string>() == "exact") {
      EXPECT_NEAR(t.p_value, scipy_p, kExactPTolerance) << name;
    } else {
      EXPECT_NEAR(t.p_value, scipy_p, kApproxPTolerance) << name;
    }
  }
}

TEST(WilcoxonTest, ExactWithTiesMatchesBruteForceEnumeration) {
  const nlohmann::json fixture = load_fixture("wilcoxon_fixture.json");
  std::vector<std::vector<double>> cases;
  for (const auto& c : fixture["cases"])
    if (c["n_nonzero"].get<std::size_t>() <= 16) cases.push_back(c["d"].get<std::vector<double>>());
  // Random differences on a coarse grid: many ties and some zeros.
  Rng rng(31);
  for (int k = 0; k < 20; ++k) {
    std::vector<double> d(1 + rng.uniform_index(14));
    for (double& x : d) x = std::round(rng.normal(0.3, 1.5));
    cases.push_back(d);
  }
  for (const auto& d : cases) {
    double w_plus = 0;
    const double p = brute_force_wilcoxon_p(d, &w_plus);
    const PairedTest t = wilcoxon_signed_rank(d, std::vector<double>(d.size(), 0.0));
    if (t.n == 0) {
      EXPECT_EQ(t.p_value, 1.0);
      continue;
    }
    EXPECT_EQ(t.statistic, w_plus);
    EXPECT_NEAR(t.p_value, p, kExactPTolerance) << "n " << t.n << " W+ " << w_plus;
  }
}

TEST(WilcoxonTest, AllPositiveDifferencesGiveTwiceTheExtremeTail) {
  // W+ = 15 is the maximum; only the all-positive assignment reaches it: p = 2 / 2^5.
  const PairedTest t = wilcoxon_signed_rank({2, 4, 6, 8, 10}, {1, 2, 3, 4, 5});
  EXPECT_EQ(t.n, 5u);
  EXPECT_EQ(t.wins_a, 5u);
  EXPECT_EQ(t.statistic, 15.0);
  EXPECT_NEAR(t.p_value, 2.0 / 32.0, kExactPTolerance);
  EXPECT_EQ(t.median_difference, 3.0);
  // The mirror image has W+ = 0 and the same two-sided p.
  const PairedTest m = wilcoxon_signed_rank({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10});
  EXPECT_EQ(m.statistic, 0.0);
  EXPECT_EQ(m.wins_a, 0u);
  EXPECT_NEAR(m.p_value, 2.0 / 32.0, kExactPTolerance);
}

TEST(WilcoxonTest, ZerosAndNaNPairsAreDropped) {
  const PairedTest t =
      wilcoxon_signed_rank({1, 2, 3, 4, 5, 7, 7, kNaN, 1}, {0, 0, 0, 0, 0, 7, 7, 0, kNaN});
  EXPECT_EQ(t.n, 5u);
  EXPECT_EQ(t.n_zero, 2u);
  EXPECT_EQ(t.statistic, 15.0);
  EXPECT_NEAR(t.p_value, 2.0 / 32.0, kExactPTolerance);
  // The median difference is over every non-NaN pair, zeros included: {0, 0, 1, 2, 3, 4, 5}.
  EXPECT_EQ(t.median_difference, 2.0);
}

TEST(WilcoxonTest, NoNonZeroDifferenceGivesPOne) {
  const PairedTest t = wilcoxon_signed_rank({1, 2, 3}, {1, 2, 3});
  EXPECT_EQ(t.n, 0u);
  EXPECT_EQ(t.n_zero, 3u);
  EXPECT_EQ(t.p_value, 1.0);
  EXPECT_THROW(wilcoxon_signed_rank({1, 2}, {1}), std::invalid_argument);
}

TEST(AucTest, MatchesScikitLearnOnEveryFixtureCase) {
  const nlohmann::json fixture = load_fixture("auc_fixture.json");
  ASSERT_FALSE(fixture["cases"].empty());
  for (const auto& c : fixture["cases"]) {
    const auto scores = c["scores"].get<std::vector<double>>();
    const auto labels = c["labels"].get<std::vector<int>>();
    EXPECT_NEAR(auc(scores, labels), c["auc"].get<double>(), kAucTolerance)
        << c["name"].get<std::string>();
  }
}

TEST(AucTest, HandCases) {
  EXPECT_EQ(auc({0.1, 0.2, 0.8, 0.9}, {0, 0, 1, 1}), 1.0);
  EXPECT_EQ(auc({0.1, 0.2, 0.8, 0.9}, {1, 1, 0, 0}), 0.0);
  EXPECT_EQ(auc({0.5, 0.5, 0.5, 0.5}, {0, 1, 0, 1}), 0.5);
  // One of the 2 x 2 pairs is ordered wrongly: 3/4.
  EXPECT_EQ(auc({0.1, 0.6, 0.5, 0.9}, {0, 0, 1, 1}), 0.75);
  EXPECT_TRUE(std::isnan(auc({0.1, 0.2}, {1, 1})));
  EXPECT_TRUE(std::isnan(auc({0.1, 0.2}, {0, 0})));
  EXPECT_THROW(auc({0.1}, {0, 1}), std::invalid_argument);
}

TEST(RocCurveTest, RunsFromOriginToOneOne) {
  const std::vector<RocPoint> c = roc_curve({0.9, 0.8, 0.7, 0.1}, {1, 0, 1, 0});
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c.front().fpr, 0.0);
  EXPECT_EQ(c.front().tpr, 0.0);
  EXPECT_EQ(c.back().fpr, 1.0);
  EXPECT_EQ(c.back().tpr, 1.0);
  // Descending thresholds: TP, FP, TP, FP.
  EXPECT_EQ(c[1].fpr, 0.0);
  EXPECT_EQ(c[1].tpr, 0.5);
  EXPECT_EQ(c[2].fpr, 0.5);
  EXPECT_EQ(c[2].tpr, 0.5);
  EXPECT_EQ(c[3].fpr, 0.5);
  EXPECT_EQ(c[3].tpr, 1.0);
  EXPECT_TRUE(roc_curve({0.1, 0.2}, {1, 1}).empty());
}

TEST(RocCurveTest, TiedScoresGiveOneDiagonalStep) {
  const std::vector<RocPoint> c = roc_curve({0.9, 0.5, 0.5, 0.1}, {1, 1, 0, 0});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[1].fpr, 0.0);
  EXPECT_EQ(c[1].tpr, 0.5);
  // The tied positive and negative enter together: (0, 0.5) straight to (0.5, 1).
  EXPECT_EQ(c[2].fpr, 0.5);
  EXPECT_EQ(c[2].tpr, 1.0);
  const std::vector<RocPoint> all_tied = roc_curve({3, 3, 3, 3}, {0, 1, 1, 0});
  ASSERT_EQ(all_tied.size(), 2u);
  EXPECT_EQ(all_tied[1].fpr, 1.0);
  EXPECT_EQ(all_tied[1].tpr, 1.0);
}

TEST(RocCurveTest, TrapezoidAreaEqualsAucOnRandomCases) {
  Rng rng(77);
  for (int k = 0; k < 200; ++k) {
    const std::size_t n = 2 + rng.uniform_index(60);
    std::vector<double> scores(n);
    std::vector<int> labels(n);
    // Scores rounded to a coarse grid so that ties (diagonal steps) are common.
    const double grid = k % 2 ? 0.5 : 1e-3;
    for (std::size_t i = 0; i < n; ++i) {
      labels[i] = i < 2 ? static_cast<int>(i) : static_cast<int>(rng.uniform_index(2));
      scores[i] = std::round((labels[i] + rng.normal(0.0, 1.0)) / grid) * grid;
    }
    const std::vector<RocPoint> c = roc_curve(scores, labels);
    ASSERT_GE(c.size(), 2u);
    EXPECT_EQ(c.front().fpr, 0.0);
    EXPECT_EQ(c.front().tpr, 0.0);
    EXPECT_EQ(c.back().fpr, 1.0);
    EXPECT_EQ(c.back().tpr, 1.0);
    std::vector<double> distinct = scores;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    EXPECT_EQ(c.size(), distinct.size() + 1) << "one point per distinct threshold";
    double area = 0;
    for (std::size_t i = 1; i < c.size(); ++i) {
      ASSERT_GE(c[i].fpr, c[i - 1].fpr);
      ASSERT_GE(c[i].tpr, c[i - 1].tpr);
      area += (c[i].fpr - c[i - 1].fpr) * 0.5 * (c[i].tpr + c[i - 1].tpr);
    }
    EXPECT_NEAR(area, auc(scores, labels), kAucTolerance) << "case " << k << " n " << n;
  }
}

TEST(RocAtTest, InterpolatesLinearlyAndTakesTheTopOfVerticalSegments) {
  const std::vector<RocPoint> curve{{0.0, 0.0}, {0.0, 0.4}, {0.2, 0.6}, {0.6, 0.6}, {1.0, 1.0}};
  const std::vector<double> grid{0.0, 0.1, 0.2, 0.4, 0.8, 1.0};
  const std::vector<double> expected{0.4, 0.5, 0.6, 0.6, 0.8, 1.0};
  const std::vector<double> tpr = roc_at(curve, grid);
  ASSERT_EQ(tpr.size(), grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i)
    EXPECT_NEAR(tpr[i], expected[i], kArithmeticTolerance) << "fpr " << grid[i];
  const std::vector<double> none = roc_at({}, {0.0, 0.5});
  ASSERT_EQ(none.size(), 2u);
  EXPECT_TRUE(std::isnan(none[0]) && std::isnan(none[1]));
}

// Reference values: scipy.stats.binomtest(k, n).proportion_ci(method="wilson") and
// binomtest(a, a + b, 0.5).pvalue (SciPy 1.10).
TEST(WilsonInterval, MatchesScipy) {
  struct Case {
    std::size_t k, n;
    double low, high;
  };
  for (const Case& c :
       {Case{7, 10, 0.39677814746114526, 0.892208732593699}, Case{0, 12, 0.0, 0.24249400665524085},
        Case{12, 12, 0.7575059933447592, 1.0},
        Case{45, 152, 0.22922988125989235, 0.372929900423523}}) {
    const Interval i = wilson_interval(c.k, c.n);
    EXPECT_NEAR(i.low, c.low, 1e-9) << c.k << "/" << c.n;
    EXPECT_NEAR(i.high, c.high, 1e-9) << c.k << "/" << c.n;
  }
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0).low));
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
}

TEST(McNemarExact, MatchesScipyBinomTest) {
  EXPECT_NEAR(mcnemar_exact(3, 10), 0.09228515625, 1e-12);
  EXPECT_NEAR(mcnemar_exact(0, 5), 0.0625, 1e-12);
  EXPECT_NEAR(mcnemar_exact(6, 6), 1.0, 1e-12);
  EXPECT_NEAR(mcnemar_exact(20, 1), 2.09808349609375e-05, 1e-15);
  EXPECT_EQ(mcnemar_exact(0, 0), 1.0);
}

TEST(Holm, StepDownAdjustmentByHand) {
  // Sorted 0.01, 0.03, 0.04: 3 x 0.01 = 0.03; 2 x 0.03 = 0.06; 1 x 0.04 = 0.04 -> max 0.06.
  const std::vector<double> adj = holm_adjust({0.01, 0.04, 0.03});
  ASSERT_EQ(adj.size(), 3u);
  EXPECT_DOUBLE_EQ(adj[0], 0.03);
  EXPECT_DOUBLE_EQ(adj[1], 0.06);
  EXPECT_DOUBLE_EQ(adj[2], 0.06);
  EXPECT_EQ(holm_adjust({0.6, 0.7}), (std::vector<double>{1.0, 1.0}));  // capped at 1
  EXPECT_TRUE(holm_adjust({}).empty());
}

}  // namespace
}  // namespace tabletop
