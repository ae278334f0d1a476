#include "grid_scenes/grid_scenes.hpp"

#include <cmath>

#include "tabletop/maps/training_samples.hpp"

namespace tabletop::studies::grid_scenes {

maps::OccupancyGrid observe(const synth::Scene2D& scene, const CameraOptions& camera, Rng& rng) {
  maps::OccupancyGrid grid(scene.cols, scene.rows);
  const double max_heading = camera.max_heading_deg * M_PI / 180.0;
  maps::CameraPose2D pose;
  pose.position = Eigen::Vector2d(-camera.offset_cells, 0.5 * (scene.rows - 1));
  for (int obs = 0; obs < camera.observations; ++obs) {
    pose.heading_rad = rng.uniform(-max_heading, max_heading);
    maps::integrate_scan(grid, synth::simulate_scan(scene, pose, camera.beam, rng), camera.beam);
  }
  return grid;
}

GridScene synthetic_scene(const synth::Scene2DParams& params, const CameraOptions& camera,
                          std::uint64_t seed, const char* stream, std::size_t index) {
  Rng rng = Rng::derive(seed, stream, index);
  GridScene g;
  g.scene = synth::generate_scene2d(params, rng);
  g.camera = observe(g.scene, camera, rng);
  g.arm_anchor = Eigen::Vector2d(0, params.rows / 2);
  return g;
}

TrainingSet draw_training(const std::vector<Eigen::Vector2d>& coords,
                          const std::vector<double>& prob, std::size_t max_occupied,
                          std::size_t n_free, bool by_confidence, Rng& rng) {
  const auto sel = maps::select_training_cells(prob, max_occupied, n_free, rng, by_confidence);
  std::vector<std::size_t> cells = sel.occupied;
  cells.insert(cells.end(), sel.free.begin(), sel.free.end());
  TrainingSet t;
  t.occupied = sel.occupied.size();
  t.free = sel.free.size();
  t.x.resize(static_cast<Eigen::Index>(cells.size()), 2);
  t.y.resize(static_cast<Eigen::Index>(cells.size()));
  for (std::size_t k = 0; k < cells.size(); ++k) {
    t.x.row(static_cast<Eigen::Index>(k)) = coords[cells[k]].transpose();
    t.y(static_cast<Eigen::Index>(k)) = prob[cells[k]] > 0.5 ? 1.0 : -1.0;
  }
  return t;
}

}  // namespace tabletop::studies::grid_scenes
