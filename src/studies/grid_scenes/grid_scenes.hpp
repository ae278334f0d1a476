#pragma once
// What studies 1 and 2 share: the 2-D table tops (study 1's synthetic scenes and their keys),
// the camera that observes them from the left into an occupancy grid, the GP's initial
// hyperparameter keys, and the confidence-weighted training draw from the observed cells.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "tabletop/core/options.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/gp/kernels.hpp"
#include "tabletop/maps/occupancy_grid.hpp"
#include "tabletop/synth/scene2d.hpp"

namespace tabletop::studies::grid_scenes {

struct CameraOptions {
  int observations = 3;           // all from one position
  double offset_cells = 10.0;     // distance to the left of the grid's left column [cells]
  double max_heading_deg = 30.0;  // viewing directions uniform in +/- this about the x axis [deg]
  maps::BeamSensorParams beam;    // field of view, beams, range noise, inverse sensor model
};

/// scene.*: the synthetic scene, filling the Scene2DParams at `path`.
template <class O, class... Path>
void add_scene_keys(OptionSchema<O>& s, Path... path) {
  using Sc = synth::Scene2DParams;
  s.add("scene.cols", {8, 1000}, "Grid width [cells].", path..., &Sc::cols);
  s.add("scene.rows", {8, 1000}, "Grid height [cells].", path..., &Sc::rows);
  s.add("scene.objects", {0, 200}, "Objects per scene (overlaps allowed).", path..., &Sc::objects);
  s.add("scene.min_size_cells", {0.5, 500}, "Smallest semi-axis / half side of an object [cells].",
        path..., &Sc::min_size_cells);
  s.add("scene.max_size_cells", {0.5, 500}, "Largest semi-axis / half side of an object [cells].",
        path..., &Sc::max_size_cells);
  s.add("scene.max_aspect", {1.0, 20.0}, "Largest aspect ratio of ellipses and rectangles.",
        path..., &Sc::max_aspect);
}

/// camera.*: the camera on the left, filling the CameraOptions at `path`.
template <class O, class... Path>
void add_camera_keys(OptionSchema<O>& s, Path... path) {
  using C = CameraOptions;
  using B = maps::BeamSensorParams;
  s.add("camera.observations", {1, 100}, "Camera observations per scene, all from one position.",
        path..., &C::observations);
  s.add("camera.offset_cells", {0.0, 1000},
        "Camera distance to the left of the grid's left column [cells].", path...,
        &C::offset_cells);
  s.add("camera.max_heading_deg", {0.0, 89.0},
        "Viewing directions are uniform in +/- this angle about the grid's x axis [deg].", path...,
        &C::max_heading_deg);
  s.add("camera.fov_deg", {1.0, 179.0}, "Horizontal field of view [deg].", path..., &C::beam,
        &B::fov_deg);
  s.add("camera.beam_spacing_deg", {0.01, 10.0}, "Angle between neighbouring beams [deg].", path...,
        &C::beam, &B::beam_spacing_deg);
  s.add("camera.range_noise_cells", {0.01, 20.0}, "Std of the Gaussian range noise [cells].",
        path..., &C::beam, &B::range_noise_cells);
  s.add("camera.max_range_cells", {1.0, 10000}, "Range of a beam with no return [cells].", path...,
        &C::beam, &B::max_range_cells);
  s.add("camera.p_hit", {0.5, 0.999},
        "Inverse sensor model: p(occ) at the measured range on the beam axis.", path..., &C::beam,
        &B::p_hit);
  s.add("camera.p_free", {0.001, 0.5},
        "Inverse sensor model: p(occ) in front of the hit on the beam axis.", path..., &C::beam,
        &B::p_free);
  s.add("camera.angular_sigma_deg", {0.001, 10.0},
        "Gaussian fall-off of the evidence away from a beam's axis [deg].", path..., &C::beam,
        &B::angular_sigma_deg);
}

/// gp.init.*: the GP's initial hyperparameters [cells], filling the KernelInit at `path`.
template <class O, class... Path>
void add_kernel_init_keys(OptionSchema<O>& s, Path... path) {
  using K = gp::KernelInit;
  s.add("gp.init.length_scale_cells", {1e-3, 1e4},
        "Initial length scale of SE, SEARD, Matern and RQ [cells].", path..., &K::length_scale);
  s.add("gp.init.signal_std", {1e-3, 1e3}, "Initial signal standard deviation sf.", path...,
        &K::signal_std);
  s.add("gp.init.rq_alpha", {1e-3, 1e3}, "Initial RQ shape alpha.", path..., &K::rq_alpha);
  s.add("gp.init.nn_sigma0", {1e-3, 1e3}, "Initial NN bias-weight std sigma0.", path...,
        &K::nn_sigma0);
  s.add("gp.init.nn_sigma_per_cell", {1e-5, 1e3}, "Initial NN input-weight std sigma [1/cells].",
        path..., &K::nn_sigma);
}

/// The camera's occupancy grid of a scene: `observations` scans from the left of the grid at
/// mid-height, each with a heading drawn from `rng`.
maps::OccupancyGrid observe(const synth::Scene2D& scene, const CameraOptions& camera, Rng& rng);

/// A synthetic scene and its camera grid, the same for every study that uses stream `stream`
/// (study 1's scenes: "occupancy-kernels/scene").
struct GridScene {
  synth::Scene2D scene;  // the truth: scene.occupied (recorded scenes have no shapes)
  maps::OccupancyGrid camera;
  // Where the arm starts, beside the camera, in cell coordinates (cell (w, v) at (w, v)): the
  // middle of the left column (synthetic), the sensor's projection on the table (recorded).
  Eigen::Vector2d arm_anchor = Eigen::Vector2d::Zero();
};
GridScene synthetic_scene(const synth::Scene2DParams& params, const CameraOptions& camera,
                          std::uint64_t seed, const char* stream, std::size_t index);

/// Training cells drawn from candidates (coordinates and p(occ)): at most `max_occupied`
/// occupied and `n_free` free, by confidence |p - 0.5| or uniformly; labels +1 / -1.
struct TrainingSet {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  std::size_t occupied = 0, free = 0;
};
TrainingSet draw_training(const std::vector<Eigen::Vector2d>& coords,
                          const std::vector<double>& prob, std::size_t max_occupied,
                          std::size_t n_free, bool by_confidence, Rng& rng);

}  // namespace tabletop::studies::grid_scenes
