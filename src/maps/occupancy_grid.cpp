#include "tabletop/maps/occupancy_grid.hpp"

#include <cmath>
#include <stdexcept>

namespace tabletop::maps {

OccupancyGrid::OccupancyGrid(int c, int r) : cols(c), rows(r) {
  if (c <= 0 || r <= 0)
    throw std::invalid_argument("OccupancyGrid: size " + std::to_string(c) + " x " +
                                std::to_string(r) + " must be positive");
  log_odds.assign(static_cast<std::size_t>(c) * r, 0.0);
}

double OccupancyGrid::probability(std::size_t i) const {
  return 1.0 / (1.0 + std::exp(-log_odds[i]));
}

void OccupancyGrid::update(std::size_t i, double p) {
  if (p == 0.5) return;
  log_odds[i] += std::log(p / (1.0 - p));
}

std::vector<double> beam_angles(const BeamSensorParams& params) {
  const double spacing = params.beam_spacing_deg * M_PI / 180.0;
  const double half_fov = 0.5 * params.fov_deg * M_PI / 180.0;
  const int half = static_cast<int>(std::floor(half_fov / spacing + 1e-9));
  std::vector<double> angles;
  for (int k = -half; k <= half; ++k) angles.push_back(k * spacing);
  return angles;
}

double inverse_sensor_model(double range, double offset_rad, double z, bool hit,
                            const BeamSensorParams& params) {
  const double sigma_r = params.range_noise_cells;
  const double sigma_a = params.angular_sigma_deg * M_PI / 180.0;
  const double angular = std::exp(-0.5 * offset_rad * offset_rad / (sigma_a * sigma_a));
  if (!hit) return range < z ? 0.5 - (0.5 - params.p_free) * angular : 0.5;
  if (range < z - 2.0 * sigma_r) return 0.5 - (0.5 - params.p_free) * angular;
  if (range <= z + 2.0 * sigma_r) {
    const double d = (range - z) / sigma_r;
    return 0.5 + (params.p_hit - 0.5) * angular * std::exp(-0.5 * d * d);
  }
  return 0.5;
}

void integrate_scan(OccupancyGrid& grid, const BeamScan& scan, const BeamSensorParams& params) {
  if (scan.beam_angles_rad.empty()) return;
  const double first = scan.beam_angles_rad.front();
  const double spacing = scan.beam_angles_rad.size() > 1
                             ? scan.beam_angles_rad[1] - scan.beam_angles_rad[0]
                             : params.beam_spacing_deg * M_PI / 180.0;
  const int beams = static_cast<int>(scan.beam_angles_rad.size());
  for (int v = 0; v < grid.rows; ++v) {
    for (int w = 0; w < grid.cols; ++w) {
      const double dx = w - scan.pose.position.x(), dy = v - scan.pose.position.y();
      const double range = std::hypot(dx, dy);
      if (range < 0.5) continue;
      const double bearing = std::remainder(std::atan2(dy, dx) - scan.pose.heading_rad, 2 * M_PI);
      const int k = static_cast<int>(std::lround((bearing - first) / spacing));
      if (k < 0 || k >= beams) continue;
      const double offset = bearing - scan.beam_angles_rad[k];
      if (std::fabs(offset) > 0.5 * spacing + 1e-12) continue;
      const double p =
          inverse_sensor_model(range, offset, scan.ranges_cells[k], scan.hit[k] != 0, params);
      grid.update(static_cast<std::size_t>(v) * grid.cols + w, p);
    }
  }
}

}  // namespace tabletop::maps
