#include "tabletop/explore/haptic_sensor.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tabletop::explore {
namespace {

// The distal matrix's rounded tip: the outer cells of its last three rows (4 + 4 + 2 = 10).
bool tip_missing(int col, int row, int cols, int rows) {
  const int from_tip = rows - 1 - row;
  const int from_side = std::min(col, cols - 1 - col);
  return (from_tip <= 1 && from_side <= 1) || (from_tip == 2 && from_side == 0);
}

}  // namespace

std::vector<TactileLayout::Taxel> TactileLayout::taxels() const {
  std::vector<Taxel> out;
  for (int r = 0; r < distal_rows; ++r)
    for (int c = 0; c < distal_cols; ++c)
      if (!tip_missing(c, r, distal_cols, distal_rows)) out.push_back({c, r, 0});
  for (int r = 0; r < proximal_rows; ++r)
    for (int c = 0; c < proximal_cols; ++c) out.push_back({c, r, 1});
  return out;
}

NoiseProfile NoiseProfile::learn(const std::vector<Eigen::VectorXd>& readings) {
  if (readings.empty()) throw std::invalid_argument("NoiseProfile::learn: no readings");
  const Eigen::Index k = readings.front().size();
  const std::size_t n = readings.size();
  if (n < static_cast<std::size_t>(k) + 2)
    throw std::invalid_argument("NoiseProfile::learn: " + std::to_string(n) + " readings for " +
                                std::to_string(k) + " taxels (need at least taxels + 2)");
  NoiseProfile p;
  p.n_ = n;
  p.mean_ = Eigen::VectorXd::Zero(k);
  for (const auto& r : readings) p.mean_ += r;
  p.mean_ /= static_cast<double>(n);
  p.cov_ = Eigen::MatrixXd::Zero(k, k);
  for (const auto& r : readings) {
    const Eigen::VectorXd d = r - p.mean_;
    p.cov_.selfadjointView<Eigen::Lower>().rankUpdate(d);
  }
  p.cov_ = p.cov_.selfadjointView<Eigen::Lower>();
  p.cov_ /= static_cast<double>(n - 1);
  Eigen::LLT<Eigen::MatrixXd> llt(p.cov_);
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("NoiseProfile::learn: the sample covariance is singular");
  p.chol_ = llt.matrixL();
  return p;
}

double NoiseProfile::squared_mahalanobis(const Eigen::VectorXd& reading) const {
  const Eigen::VectorXd z = chol_.triangularView<Eigen::Lower>().solve(reading - mean_);
  return z.squaredNorm();
}

HapticSensor::HapticSensor(const HapticParams& params, Rng& rng)
    : params_(params), taxels_(TactileLayout().taxels()) {
  const auto k = static_cast<Eigen::Index>(taxels_.size());
  const TactileNoiseParams& np = params.noise;
  true_mean_.resize(k);
  for (Eigen::Index i = 0; i < k; ++i) true_mean_(i) = np.baseline + rng.normal(0, np.bias_std);
  true_cov_.resize(k, k);
  for (Eigen::Index i = 0; i < k; ++i)
    for (Eigen::Index j = 0; j < k; ++j) {
      const auto& a = taxels_[static_cast<std::size_t>(i)];
      const auto& b = taxels_[static_cast<std::size_t>(j)];
      true_cov_(i, j) =
          a.matrix != b.matrix
              ? 0.0
              : np.noise_std * np.noise_std *
                    std::pow(np.correlation, std::abs(a.col - b.col) + std::abs(a.row - b.row));
    }
  true_chol_ = Eigen::LLT<Eigen::MatrixXd>(true_cov_).matrixL();
  std::vector<Eigen::VectorXd> calibration;
  for (int s = 0; s < params.profile_readings; ++s) calibration.push_back(read(false, rng));
  profile_ = NoiseProfile::learn(calibration);
  phi_ = boost::math::quantile(boost::math::complement(boost::math::normal(), params.false_alarm));
}

Eigen::VectorXd HapticSensor::read(bool touching, Rng& rng) const {
  const auto k = static_cast<Eigen::Index>(taxels_.size());
  Eigen::VectorXd z(k);
  for (Eigen::Index i = 0; i < k; ++i) z(i) = rng.normal();
  Eigen::VectorXd r = true_mean_ + true_chol_.triangularView<Eigen::Lower>() * z;
  if (!touching) return r;
  // The edge: a line across the distal matrix through a random point, at a random angle.
  const TactileLayout layout;
  const double cx = rng.uniform(0, layout.distal_cols - 1),
               cy = rng.uniform(0, layout.distal_rows - 1);
  const double angle = rng.uniform(0, M_PI),
               peak = params_.noise.edge_pressure * rng.uniform(0.5, 1.5);
  const double nx = -std::sin(angle), ny = std::cos(angle);
  const double w = params_.noise.edge_width;
  for (Eigen::Index i = 0; i < k; ++i) {
    const auto& t = taxels_[static_cast<std::size_t>(i)];
    if (t.matrix != 0) continue;
    const double dist = (t.col - cx) * nx + (t.row - cy) * ny;
    r(i) += peak * std::exp(-0.5 * dist * dist / (w * w));
  }
  return r;
}

HapticMeasurement HapticSensor::measure(const Eigen::VectorXd& reading) const {
  const double k = static_cast<double>(taxels_.size());
  const double n = static_cast<double>(profile_.readings());
  // Hotelling: (n - k) n / ((n - 1)(n + 1) k) d^2 ~ F(k, n - k) for a new no-contact reading.
  const double f = (n - k) * n / ((n - 1) * (n + 1) * k) * profile_.squared_mahalanobis(reading);
  const double tail = boost::math::cdf(boost::math::complement(boost::math::fisher_f(k, n - k), f));
  HapticMeasurement m;
  if (tail < 0.5) {
    const double p = std::max(tail, 1e-300);
    m.distance = boost::math::quantile(boost::math::complement(boost::math::normal(), p));
  }
  m.contact = m.distance > phi_;
  m.p_empty = std::exp(-0.5 * m.distance * m.distance);
  return m;
}

double HapticSensor::log_odds(const HapticMeasurement& m) const {
  const double p_occ = m.contact ? params_.p_contact_occupied : 1 - params_.p_contact_occupied;
  return std::log(p_occ) - std::log(m.p_empty);
}

}  // namespace tabletop::explore
