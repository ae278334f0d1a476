#pragma once
// Seeded 2D table-top scenes (thesis ch. 4.1): filled circles, ellipses and rectangles with
// random size, aspect ratio, orientation and position; overlaps allowed. And the camera that
// observes them from one side with a fan of noisy range beams.
#include <cstdint>
#include <string>
#include <vector>

#include "tabletop/core/rng.hpp"
#include "tabletop/maps/occupancy_grid.hpp"

namespace tabletop::synth {

enum class ShapeKind { kCircle, kEllipse, kRectangle };

struct Shape2D {
  ShapeKind kind = ShapeKind::kCircle;
  double cx = 0, cy = 0;  // centre [cells]
  double a = 1, b = 1;    // semi-axes (circle, ellipse) or half side lengths (rectangle) [cells]
  double angle_rad = 0;   // orientation of the a axis from +w
  bool contains(double x, double y) const;
};

struct Scene2DParams {
  int cols = 70, rows = 70;
  int objects = 10;
  double min_size_cells = 2.0;  // range of the larger semi-axis / half side
  double max_size_cells = 8.0;
  double max_aspect = 3.0;  // a / b drawn uniformly in [1, max_aspect] (circles: 1)
};

struct Scene2D {
  int cols = 0, rows = 0;
  std::vector<Shape2D> shapes;
  std::vector<std::uint8_t> occupied;  // index = v * cols + w; 1 where a cell centre is inside
};

Scene2D generate_scene2d(const Scene2DParams& params, Rng& rng);

/// A beam scan of the scene: each beam is marched in steps of `step_cells` from the camera until
/// it enters an occupied cell (true range), then Gaussian range noise is added.
maps::BeamScan simulate_scan(const Scene2D& scene, const maps::CameraPose2D& pose,
                             const maps::BeamSensorParams& params, Rng& rng,
                             double step_cells = 0.05);

}  // namespace tabletop::synth
