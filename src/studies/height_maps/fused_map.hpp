#pragma once
// One scene's height map as the predictors see it: the stereo (and recognition) heights fused
// per cell by Kalman filters, which cells are known, and the truth where there is one.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "height_maps/options.hpp"
#include "recorded/recorded_scenes.hpp"
#include "tabletop/maps/kalman_height.hpp"

namespace tabletop::studies::height_maps {

struct FusedMap {
  int cols = 0, rows = 0;
  double cell_m = 0;
  std::vector<double> truth;           // every cell (empty for a recorded scene)
  std::vector<double> mean, variance;  // fused height and its variance (NaN where unknown)
  std::vector<std::uint8_t> known;
  std::optional<maps::HeightFusion> fusion;  // the filters behind mean and variance
  Eigen::Vector3d sensor_m = Eigen::Vector3d::Constant(NAN);  // recorded: the sensor [m, map frame]
};

/// One more measurement of `cell` (a haptic height) fused by the cell's Kalman filter.
void fuse_measurement(FusedMap& m, std::size_t cell, double z_m, double variance_m2);

/// Synthetic scene `scene` at `resolution` cells per side: rendered by the stereo head from
/// `camera.observations` fixations, voted into voxels, fused per cell, with the recognition
/// sensor's heights of each fixated object when `recognition`.
FusedMap sense_and_fuse(const Options& o, std::uint64_t seed, std::size_t scene, int resolution,
                        bool recognition);

/// A recorded cloud with its table plane: projected on the table grid, voted and fused as for
/// stereo (no truth).
FusedMap fuse_recorded(const Options& o, const recorded::TableScene& scene);

/// The known cells, in index order.
std::vector<std::size_t> known_cells(const FusedMap& m);
/// The centres of `cells` [m] (one row each: x, y).
Eigen::MatrixXd cell_centres(const FusedMap& m, const std::vector<std::size_t>& cells);

}  // namespace tabletop::studies::height_maps
