#pragma once
// The tactile finger of haptic exploration (thesis ch. 4.1.2): two tactile matrices, a noise
// profile learned from readings in a known no-contact situation, contact detection by the
// Mahalanobis distance of a reading from that profile, simulated contact readings from the
// pressure pattern of a touched edge, and the reading's occupancy evidence for the map
// (eq. 4.2-4.6).
//
// Our reading of the distance (the protocol's d): with 152 taxels a no-contact reading's
// squared Mahalanobis distance is about 152, so exp(-d^2 / 2) would call every reading
// impossible under "empty". The distance is therefore standardised by its own null
// distribution: s = Phi^-1(F(d^2)), F the distribution of d^2 for a new no-contact reading
// under the learned profile (Hotelling's T^2: a scaled F(k, n - k) for k taxels and n profile
// readings), clamped below at 0. Under no contact s is a standard normal clamped at 0 (not a
// half-normal), so phi is the standard normal quantile of the false-alarm rate, and
// p(z | empty) = exp(-s^2 / 2). With the protocol's p(no contact | occupied) = 0.1, a reading
// below phi but with s > sqrt(2 ln 10) = 2.146 still raises the cell's log-odds of occupancy
// (log 0.1 + s^2 / 2 > 0): under no contact that is 1.5% of the readings.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "tabletop/core/rng.hpp"

namespace tabletop::explore {

/// Taxels of the two matrices, distal first (row-major, the tip's missing cells left out).
struct TactileLayout {
  int distal_cols = 6, distal_rows = 13;  // 10 cells of its rounded tip missing
  int proximal_cols = 6, proximal_rows = 14;
  /// (column, row, matrix) of every taxel: matrix 0 distal, 1 proximal.
  struct Taxel {
    int col, row, matrix;
  };
  std::vector<Taxel> taxels() const;
};

/// How the simulated sensor behaves (the generating model; the detector never sees it).
struct TactileNoiseParams {
  double baseline = 20.0;       // mean no-contact reading [counts]
  double bias_std = 2.0;        // spread of the per-taxel offsets of the baseline [counts]
  double noise_std = 1.5;       // per-reading noise [counts]
  double correlation = 0.3;     // of the noise of neighbouring taxels (rho^Manhattan distance)
  double edge_pressure = 30.0;  // peak pressure of a touched edge [counts], times U[0.5, 1.5]
  double edge_width = 1.0;      // Gaussian half width of the edge's pressure line [taxels]
};

struct HapticParams {
  TactileNoiseParams noise;
  int profile_readings = 2000;      // no-contact readings the profile is learned from
  double false_alarm = 1e-3;        // P(contact | no contact) that sets phi
  double p_contact_occupied = 0.9;  // p(contact | occupied); p(no contact | occupied) = 0.1
};

/// Mean and covariance of no-contact readings, estimated from samples.
class NoiseProfile {
 public:
  /// std::invalid_argument with fewer readings than taxels + 2 (no usable covariance).
  static NoiseProfile learn(const std::vector<Eigen::VectorXd>& readings);
  double squared_mahalanobis(const Eigen::VectorXd& reading) const;
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::MatrixXd& covariance() const { return cov_; }
  std::size_t readings() const { return n_; }

 private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd cov_, chol_;  // chol_: lower Cholesky factor of cov_
  std::size_t n_ = 0;
};

/// What one reading says.
struct HapticMeasurement {
  double distance = 0;   // s, the standardised Mahalanobis distance (>= 0)
  bool contact = false;  // s > phi
  double p_empty = 1;    // p(z | empty) = exp(-s^2 / 2)
};

class HapticSensor {
 public:
  /// Draws the sensor's generating noise (its taxel offsets and correlated noise), simulates
  /// `profile_readings` no-contact readings, learns the profile and sets phi.
  HapticSensor(const HapticParams& params, Rng& rng);

  /// A simulated reading: noise only, or noise plus a touched edge's pressure line across the
  /// distal matrix at a random offset and angle.
  Eigen::VectorXd read(bool touching, Rng& rng) const;
  HapticMeasurement measure(const Eigen::VectorXd& reading) const;
  /// The reading's evidence for the touched cell: log p(z | occupied) - log p(z | empty), with
  /// p(z | occupied) = p_contact_occupied for a contact and 1 - that for none.
  double log_odds(const HapticMeasurement& m) const;

  double phi() const { return phi_; }
  const NoiseProfile& profile() const { return profile_; }
  /// The generating model (for tests of the learned profile).
  const Eigen::VectorXd& true_mean() const { return true_mean_; }
  const Eigen::MatrixXd& true_covariance() const { return true_cov_; }

 private:
  HapticParams params_;
  std::vector<TactileLayout::Taxel> taxels_;
  Eigen::VectorXd true_mean_;
  Eigen::MatrixXd true_cov_, true_chol_;
  NoiseProfile profile_;
  double phi_ = 0;
};

}  // namespace tabletop::explore
