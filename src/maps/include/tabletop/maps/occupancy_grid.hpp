#pragma once
// 2D occupancy grid in log-odds with the Gaussian beam sensor model (Elfes 1989) and Bayes'
// rule in log-odds form (thesis eq. 4.2). Cell (w, v) has its centre at coordinates (w, v)
// [cells]; w runs along the table's x axis (columns), v along y (rows); index = v * cols + w.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace tabletop::maps {

struct OccupancyGrid {
  int cols = 0, rows = 0;
  std::vector<double> log_odds;  // 0 = p(occ) 0.5, the prior
  OccupancyGrid() = default;
  OccupancyGrid(int cols, int rows);
  std::size_t size() const { return log_odds.size(); }
  double probability(std::size_t i) const;
  /// A cell is observed once any measurement has given it evidence (log-odds != 0).
  bool observed(std::size_t i) const { return log_odds[i] != 0.0; }
  /// Bayes update with an inverse-sensor probability p: l += log(p / (1 - p)).
  void update(std::size_t i, double p);
};

struct BeamSensorParams {
  double fov_deg = 45.0;            // full horizontal field of view
  double beam_spacing_deg = 0.5;    // angle between neighbouring beams
  double range_noise_cells = 1.0;   // std of the Gaussian range noise [cells]
  double max_range_cells = 120.0;   // a beam with no hit reads this range
  double p_hit = 0.9;               // inverse-model p(occ) at the measured range on the beam axis
  double p_free = 0.35;             // inverse-model p(occ) in front of the hit on the beam axis
  double angular_sigma_deg = 0.25;  // Gaussian fall-off of the evidence away from the beam axis
};

struct CameraPose2D {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [cells]
  double heading_rad = 0.0;                            // optical axis, from the +w axis
};

/// One camera observation: a fan of beams and their measured ranges.
struct BeamScan {
  CameraPose2D pose;
  std::vector<double> beam_angles_rad;  // relative to the heading, ascending, evenly spaced
  std::vector<double> ranges_cells;     // measured (noisy) range of each beam
  std::vector<std::uint8_t> hit;        // 0: no return within max range
};

/// Beam angles of a fan covering the field of view, ascending and centred on the axis.
std::vector<double> beam_angles(const BeamSensorParams& params);

/// Inverse sensor model of one beam: p(occ) of a cell at range `range` and angle `offset_rad`
/// from the beam axis given measured range z; 0.5 means no evidence. In front of the hit
/// (range < z - 2 sigma) the cell is evidence for free; within 2 sigma of z, evidence for
/// occupied with a Gaussian fall-off in range; behind the hit, no evidence. Both are weighted by
/// a Gaussian of the angle offset. A beam without a hit gives free evidence up to z.
double inverse_sensor_model(double range, double offset_rad, double z, bool hit,
                            const BeamSensorParams& params);

/// Updates every cell in the field of view with the beam nearest to it in angle.
void integrate_scan(OccupancyGrid& grid, const BeamScan& scan, const BeamSensorParams& params);

}  // namespace tabletop::maps
