#include "tabletop/core/stats.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "tabletop/core/rng.hpp"

namespace tabletop {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median_of(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Mid-ranks (1-based) of `v`, ties sharing the mean of their ranks.
std::vector<double> mid_ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto i, auto j) { return v[i] < v[j]; });
  std::vector<double> ranks(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double r = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = r;
    i = j + 1;
  }
  return ranks;
}

}  // namespace

double student_t_975(double dof) {
  if (!(dof > 0)) return kNaN;
  return boost::math::quantile(boost::math::students_t(dof), 0.975);
}

namespace {

// Type-7 quantile of sorted values.
double quantile_sorted(const std::vector<double>& sorted, double p) {
  const double h = (static_cast<double>(sorted.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// The means of the bootstrap resamples of v: all n^n for n <= 5, else 4,000 seeded draws.
std::vector<double> bootstrap_means(const std::vector<double>& v) {
  const std::size_t n = v.size();
  const auto nn = static_cast<double>(n);  // sum / n, as summarize's mean is computed
  std::vector<double> means;
  if (n <= 5) {
    std::size_t total = 1;
    for (std::size_t i = 0; i < n; ++i) total *= n;
    means.reserve(total);
    std::vector<std::size_t> pick(n, 0);
    for (std::size_t r = 0; r < total; ++r) {
      double sum = 0;
      for (std::size_t i = 0; i < n; ++i) sum += v[pick[i]];
      means.push_back(sum / nn);
      for (std::size_t i = 0; i < n && ++pick[i] == n; ++i) pick[i] = 0;  // next index tuple
    }
  } else {
    constexpr std::size_t kResamples = 4000;
    Rng rng(mix64(0x626f6f7473747261ULL ^ n));  // deliberate-seed: fixed, reproducible intervals
    means.reserve(kResamples);
    for (std::size_t r = 0; r < kResamples; ++r) {
      double sum = 0;
      for (std::size_t i = 0; i < n; ++i) sum += v[rng.uniform_index(n)];
      means.push_back(sum / nn);
    }
  }
  std::sort(means.begin(), means.end());
  return means;
}

}  // namespace

Interval student_t_interval(const std::vector<double>& v) {
  const Summary s = summarize(v, false);
  if (s.n < 2) return {kNaN, kNaN};
  const double half =
      student_t_975(static_cast<double>(s.n - 1)) * s.stddev / std::sqrt(static_cast<double>(s.n));
  return {s.mean - half, s.mean + half};
}

Interval mean_interval(const std::vector<double>& v, IntervalKind* kind, bool proportion) {
  if (kind) *kind = IntervalKind::kNone;
  if (v.size() < 2) return {kNaN, kNaN};
  if (proportion) {
    std::size_t ones = 0;
    for (double x : v) {
      if (x != 0.0 && x != 1.0)
        throw std::invalid_argument("mean_interval: a proportion's value " + std::to_string(x) +
                                    " is neither 0 nor 1");
      ones += x == 1.0;
    }
    if (kind) *kind = IntervalKind::kWilson;
    return wilson_interval(ones, v.size());
  }
  if (kind) *kind = IntervalKind::kBootstrap;
  const double n = static_cast<double>(v.size());
  const double z = std::sqrt(n / (n - 1)) * student_t_975(n - 1);
  const double tail = 0.5 * std::erfc(z / std::sqrt(2.0));  // Phi(-z)
  const std::vector<double> means = bootstrap_means(v);
  // The sample mean lies inside the bootstrap distribution's range; min/max keep it inside the
  // interval also against the last bit of rounding (equal values summed in another order).
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  return {std::min(quantile_sorted(means, tail), mean),
          std::max(quantile_sorted(means, 1 - tail), mean)};
}

Summary summarize(const std::vector<double>& values, bool with_interval, bool proportion) {
  std::vector<double> v;
  for (double x : values)
    if (!std::isnan(x)) v.push_back(x);
  Summary s;
  s.n = v.size();
  if (v.empty()) {
    s.mean = s.stddev = s.ci95_low = s.ci95_high = s.median = s.min = s.max = kNaN;
    return s;
  }
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(s.n);
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.stddev = s.n > 1 ? std::sqrt(ss / static_cast<double>(s.n - 1)) : kNaN;
  s.ci95_low = s.ci95_high = kNaN;
  if (with_interval && s.n > 1) {
    const Interval ci = mean_interval(v, &s.interval, proportion);
    s.ci95_low = ci.low;
    s.ci95_high = ci.high;
  }
  s.median = median_of(v);
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p[a] < p[b]; });
  std::vector<double> adj(p.size());
  double running = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(p.size() - k) * p[order[k]]));
    adj[order[k]] = running;
  }
  return adj;
}

PairedTest wilcoxon_signed_rank(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("wilcoxon_signed_rank: sizes differ");
  PairedTest t;
  std::vector<double> all_diffs, diffs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) || std::isnan(b[i])) continue;
    const double d = a[i] - b[i];
    all_diffs.push_back(d);
    if (d > 0) ++t.wins_a;
    if (d == 0)
      ++t.n_zero;
    else
      diffs.push_back(d);
  }
  t.median_difference = median_of(all_diffs);
  t.n = diffs.size();
  if (t.n == 0) {
    t.p_value = 1.0;
    return t;
  }
  std::vector<double> absd(diffs.size());
  for (std::size_t i = 0; i < diffs.size(); ++i) absd[i] = std::fabs(diffs[i]);
  const std::vector<double> ranks = mid_ranks(absd);
  // Doubled ranks are integers even with ties (mid-ranks are multiples of 1/2).
  std::vector<long> r2(ranks.size());
  long total = 0, w2 = 0;
  for (std::size_t i = 0; i < ranks.size(); ++i) {
    r2[i] = std::lround(2 * ranks[i]);
    total += r2[i];
    if (diffs[i] > 0) w2 += r2[i];
  }
  t.statistic = 0.5 * static_cast<double>(w2);
  // count[s] = number of sign assignments (as a probability) whose doubled W+ equals s.
  std::vector<double> prob(static_cast<std::size_t>(total) + 1, 0.0);
  prob[0] = 1.0;
  long reach = 0;
  for (long r : r2) {
    for (long s = reach; s >= 0; --s) {
      if (prob[s] == 0) continue;
      prob[s + r] += 0.5 * prob[s];
      prob[s] *= 0.5;
    }
    reach += r;
  }
  // Two-sided: twice the smaller tail, capped at 1.
  double lower = 0, upper = 0;
  for (long s = 0; s <= total; ++s) {
    if (s <= w2) lower += prob[s];
    if (s >= w2) upper += prob[s];
  }
  t.p_value = std::min(1.0, 2.0 * std::min(lower, upper));
  return t;
}

double auc(const std::vector<double>& scores, const std::vector<int>& labels) {
  if (scores.size() != labels.size()) throw std::invalid_argument("auc: sizes differ");
  const std::vector<double> ranks = mid_ranks(scores);
  double rank_sum = 0;
  std::size_t pos = 0;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == 1) rank_sum += ranks[i], ++pos;
  const std::size_t neg = labels.size() - pos;
  if (pos == 0 || neg == 0) return kNaN;
  // Mann-Whitney U of the positives divided by the number of pairs.
  const double u = rank_sum - 0.5 * static_cast<double>(pos) * static_cast<double>(pos + 1);
  return u / (static_cast<double>(pos) * static_cast<double>(neg));
}

std::vector<RocPoint> roc_curve(const std::vector<double>& scores, const std::vector<int>& labels) {
  if (scores.size() != labels.size()) throw std::invalid_argument("roc_curve: sizes differ");
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](auto i, auto j) { return scores[i] > scores[j]; });
  const double pos = static_cast<double>(std::count(labels.begin(), labels.end(), 1));
  const double neg = static_cast<double>(labels.size()) - pos;
  if (pos == 0 || neg == 0) return {};
  std::vector<RocPoint> curve{{0.0, 0.0}};
  double tp = 0, fp = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    (labels[order[i]] == 1 ? tp : fp) += 1;
    if (i + 1 == order.size() || scores[order[i + 1]] != scores[order[i]])
      curve.push_back({fp / neg, tp / pos});
  }
  return curve;
}

std::vector<double> roc_at(const std::vector<RocPoint>& curve,
                           const std::vector<double>& fpr_grid) {
  std::vector<double> out;
  out.reserve(fpr_grid.size());
  if (curve.empty()) {
    out.assign(fpr_grid.size(), kNaN);
    return out;
  }
  for (double f_raw : fpr_grid) {
    const double f = std::clamp(f_raw, 0.0, 1.0);
    // The last point with fpr <= f, and the next one; vertical segments take their top.
    std::size_t k = 0;
    while (k + 1 < curve.size() && curve[k + 1].fpr <= f) ++k;
    if (k + 1 == curve.size() || curve[k].fpr == f) {
      out.push_back(curve[k].tpr);
      continue;
    }
    const RocPoint& p = curve[k];
    const RocPoint& q = curve[k + 1];
    out.push_back(p.tpr + (q.tpr - p.tpr) * (f - p.fpr) / (q.fpr - p.fpr));
  }
  return out;
}

Interval wilson_interval(std::size_t k, std::size_t n) {
  if (k > n)
    throw std::invalid_argument("wilson_interval: " + std::to_string(k) + " successes in " +
                                std::to_string(n) + " trials");
  if (n == 0) return {NAN, NAN};
  const double z = 1.959963984540054;  // standard normal 0.975 quantile
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double denom = 1 + z * z / nn;
  const double centre = (p + z * z / (2 * nn)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / denom;
  // Clamped only against rounding at k = 0 and k = n, where the bound is exactly 0 or 1.
  return {k == 0 ? 0.0 : centre - half, k == n ? 1.0 : centre + half};
}

double mcnemar_exact(std::size_t only_a, std::size_t only_b) {
  const std::size_t n = only_a + only_b, k = std::min(only_a, only_b);
  if (n == 0) return 1.0;
  // P(X <= k) for X ~ Binomial(n, 1/2), summed in log space (n may be large).
  double tail = 0;
  for (std::size_t i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                     static_cast<double>(n) * std::log(2.0));
  return std::min(1.0, 2 * tail);
}

}  // namespace tabletop
