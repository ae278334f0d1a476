#pragma once
// Scores of (probabilistic) regression on held-out targets: the standardised mean squared error
// (SMSE, thesis eq. 4.39) and the mean standardised log loss (MSLL, Rasmussen & Williams 2006,
// eq. 2.34), which also scores the predictive variance.
//
// Entry selection, the same in every function: entry i takes part when `mask` is empty or
// mask[i] != 0, and every input at i (truth, prediction, variance) is finite; other entries are
// skipped (NaN marks an unobserved target or an unpredicted query; report coverage beside the
// score). Variances are population variances (divide by the count, not count - 1). No entry
// taking part gives NaN. Mismatched sizes throw std::invalid_argument.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tabletop {

struct MeanVariance {
  double mean = 0;      // NaN when n == 0
  double variance = 0;  // population variance (divide by n); NaN when n == 0
  std::size_t n = 0;    // entries taking part
};
/// Mean and population variance of the selected entries (e.g. the training targets that define
/// the trivial model of msll).
MeanVariance mean_and_variance(const std::vector<double>& values,
                               const std::vector<std::uint8_t>& mask = {});

/// SMSE = mean_i (y_i - mu_i)^2 / var(y), var(y) the population variance of the selected
/// targets: 0 for a perfect predictor, 1 for the constant prediction mean(y) of the same entries.
/// NaN when var(y) == 0 (constant targets) or no entry is selected.
double smse(const std::vector<double>& truth, const std::vector<double>& prediction,
            const std::vector<std::uint8_t>& mask = {});

/// MSLL = mean_i [-log p(y_i | D) + log p(y_i)], with p(y_i | D) = N(y_i; mu_i, s2_i) the
/// predictive density (s2_i the variance of y*, noise included) and p(y_i) = N(y_i; train_mean,
/// train_variance) the trivial model fitted to the training targets. Negative is better than the
/// trivial model, which scores exactly 0. A selected variance <= 0 throws std::invalid_argument,
/// as does a non-finite train_mean or a train_variance that is not finite and > 0.
double msll(const std::vector<double>& truth, const std::vector<double>& mean,
            const std::vector<double>& variance, double train_mean, double train_variance,
            const std::vector<std::uint8_t>& mask = {});

}  // namespace tabletop
