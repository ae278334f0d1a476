#include "tabletop/core/regression_metrics.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace tabletop {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kLog2Pi = 1.8378770664093454836;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void check_size(const char* who, const char* field, std::size_t size, std::size_t n) {
  if (size != n)
    throw std::invalid_argument(std::string(who) + ": " + field + " has " + std::to_string(size) +
                                " entries, truth has " + std::to_string(n));
}

void check_mask(const char* who, const std::vector<std::uint8_t>& mask, std::size_t n) {
  if (!mask.empty() && mask.size() != n)
    throw std::invalid_argument(std::string(who) + ": mask has " + std::to_string(mask.size()) +
                                " entries, expected 0 or " + std::to_string(n));
}

bool selected(const std::vector<std::uint8_t>& mask, std::size_t i) {
  return mask.empty() || mask[i] != 0;
}

// Negative log density of y under N(mu, s2).
double neg_log_normal(double y, double mu, double s2) {
  const double r = y - mu;
  return 0.5 * (kLog2Pi + std::log(s2)) + 0.5 * r * r / s2;
}

}  // namespace

MeanVariance mean_and_variance(const std::vector<double>& values,
                               const std::vector<std::uint8_t>& mask) {
  check_mask("mean_and_variance", mask, values.size());
  MeanVariance mv;
  // Two passes (mean, then squared deviations): no cancellation for large offsets.
  double sum = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (selected(mask, i) && std::isfinite(values[i])) {
      sum += values[i];
      ++mv.n;
    }
  if (mv.n == 0) {
    mv.mean = mv.variance = kNaN;
    return mv;
  }
  mv.mean = sum / static_cast<double>(mv.n);
  double ss = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (selected(mask, i) && std::isfinite(values[i])) {
      const double d = values[i] - mv.mean;
      ss += d * d;
    }
  mv.variance = ss / static_cast<double>(mv.n);
  return mv;
}

double smse(const std::vector<double>& truth, const std::vector<double>& prediction,
            const std::vector<std::uint8_t>& mask) {
  const std::size_t n = truth.size();
  check_size("smse", "prediction", prediction.size(), n);
  check_mask("smse", mask, n);
  // The targets' variance over exactly the entries that are scored.
  std::vector<std::uint8_t> used(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    used[i] = selected(mask, i) && std::isfinite(truth[i]) && std::isfinite(prediction[i]);
  const MeanVariance target = mean_and_variance(truth, used);
  if (target.n == 0 || !(target.variance > 0)) return kNaN;
  double se = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (used[i]) {
      const double e = truth[i] - prediction[i];
      se += e * e;
    }
  return se / static_cast<double>(target.n) / target.variance;
}

double msll(const std::vector<double>& truth, const std::vector<double>& mean,
            const std::vector<double>& variance, double train_mean, double train_variance,
            const std::vector<std::uint8_t>& mask) {
  const std::size_t n = truth.size();
  check_size("msll", "mean", mean.size(), n);
  check_size("msll", "variance", variance.size(), n);
  check_mask("msll", mask, n);
  if (!std::isfinite(train_mean))
    throw std::invalid_argument("msll: train_mean must be finite, got " + num(train_mean));
  if (!(train_variance > 0) || !std::isfinite(train_variance))
    throw std::invalid_argument("msll: train_variance must be finite and > 0, got " +
                                num(train_variance));
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!selected(mask, i) || !std::isfinite(truth[i]) || !std::isfinite(mean[i]) ||
        !std::isfinite(variance[i]))
      continue;
    if (!(variance[i] > 0))
      throw std::invalid_argument("msll: variance[" + std::to_string(i) + "] must be > 0, got " +
                                  num(variance[i]));
    sum += neg_log_normal(truth[i], mean[i], variance[i]) -
           neg_log_normal(truth[i], train_mean, train_variance);
    ++count;
  }
  return count == 0 ? kNaN : sum / static_cast<double>(count);
}

}  // namespace tabletop
