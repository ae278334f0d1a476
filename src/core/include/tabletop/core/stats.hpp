#pragma once
// Summary statistics across scenes, paired tests, and ranking metrics (AUC, ROC).
#include <cstddef>
#include <vector>

namespace tabletop {

struct Interval {
  double low = 0, high = 0;
};

/// How a summary's 95% interval of the mean was made.
enum class IntervalKind {
  kNone,      // fewer than two values
  kWilson,    // a proportion (values 0 or 1, said by the caller): the Wilson score interval
  kBootstrap  // otherwise: the expanded percentile bootstrap (see mean_interval)
};

struct Summary {
  std::size_t n = 0;
  double mean = 0, stddev = 0;         // stddev: sample (n - 1) standard deviation
  double ci95_low = 0, ci95_high = 0;  // mean_interval; NaN when n < 2 (or not asked for)
  IntervalKind interval = IntervalKind::kNone;
  double median = 0, min = 0, max = 0;
};
/// NaN entries are ignored (they are failed or undefined trials). `with_interval` false leaves
/// the interval NaN (it is the one costly part: a bootstrap); `proportion`: see mean_interval.
Summary summarize(const std::vector<double>& values, bool with_interval = true,
                  bool proportion = false);

/// Below this many values a report notes that its intervals are rough (the bootstrap cannot
/// see tails it has not sampled, and a Wilson interval of a handful of trials is wide).
constexpr std::size_t kFewValuesForInterval = 10;

/// 95% interval of the mean of `values` (no NaN; at least two) that never leaves the range the
/// values can take, so an AUC's interval stays within [0, 1] and a distance's above 0:
/// - `proportion` (each value a success 1 or a failure 0; std::invalid_argument otherwise): the
///   Wilson score interval of the proportion. The caller says so: 0/1 values may as well be
///   counts (a number of questions that happened to be 0 or 1), whose mean is no proportion;
/// - otherwise the expanded percentile bootstrap (Hesterberg 2015, "What teachers should know
///   about the bootstrap", sec. 5): the alpha/2 and 1 - alpha/2 quantiles of the means of
///   resamples, with alpha/2 = Phi(-sqrt(n / (n - 1)) t_{0.975, n-1}) widened from 0.025 to
///   correct the plain percentile interval's narrowness at small n. It lies within
///   [min, max] of the values (for n = 2 it is exactly [min, max]). The resamples are every one
///   of the n^n equally likely ones for n <= 5 (the exact bootstrap distribution), else 4,000
///   drawn with a fixed seed mixed with n (the same values give the same interval).
/// Quantiles are interpolated between order statistics (type 7).
Interval mean_interval(const std::vector<double>& values, IntervalKind* kind = nullptr,
                       bool proportion = false);
/// The Student-t interval of the mean (for reference: it can leave the metric's range).
Interval student_t_interval(const std::vector<double>& values);

/// Two-sided 0.975 quantile of Student's t with `dof` degrees of freedom.
double student_t_975(double dof);

struct PairedTest {
  std::size_t n = 0;             // pairs with a non-zero difference (zeros are dropped: Wilcoxon)
  std::size_t n_zero = 0;        // pairs with a zero difference
  std::size_t wins_a = 0;        // pairs where a > b
  double statistic = 0;          // W+ : sum of the ranks of the positive differences
  double p_value = 1;            // two-sided, exact under the sign-flip null (ties by mid-ranks)
  double median_difference = 0;  // median of a - b over all pairs
};
/// Wilcoxon signed-rank test of a - b, exact: the null distribution of W+ is enumerated over
/// all 2^n sign assignments of the (mid-)ranks by dynamic programming, so ties are handled
/// exactly. NaN pairs are dropped.
PairedTest wilcoxon_signed_rank(const std::vector<double>& a, const std::vector<double>& b);

/// Wilson score interval (95%) of a proportion of k successes in n trials: {low, high}; {NaN,
/// NaN} for n = 0. Throws std::invalid_argument for k > n.
Interval wilson_interval(std::size_t k, std::size_t n);

/// Exact two-sided McNemar test of paired binary outcomes: `only_a` pairs where only A
/// succeeded, `only_b` where only B did; p = min(1, 2 P(X <= min(only_a, only_b))) for
/// X ~ Binomial(only_a + only_b, 1/2); 1 when there is no discordant pair.
double mcnemar_exact(std::size_t only_a, std::size_t only_b);

/// Holm's step-down adjustment of a family of p-values (in the family's order).
std::vector<double> holm_adjust(const std::vector<double>& p);

/// Area under the ROC curve: P(score of a positive > score of a negative) + 0.5 P(tie).
/// Labels are 1 (positive) and 0 (negative). NaN when either class is empty.
double auc(const std::vector<double>& scores, const std::vector<int>& labels);

struct RocPoint {
  double fpr, tpr;
};
/// The ROC curve through every distinct threshold, from (0,0) to (1,1); tied scores give one
/// diagonal step. Empty when either class is empty.
std::vector<RocPoint> roc_curve(const std::vector<double>& scores, const std::vector<int>& labels);
/// TPR at each false-positive rate of `fpr_grid`, linear between the curve's points (the
/// vertical averaging of Fawcett 2006 averages these across scenes).
std::vector<double> roc_at(const std::vector<RocPoint>& curve, const std::vector<double>& fpr_grid);

}  // namespace tabletop
