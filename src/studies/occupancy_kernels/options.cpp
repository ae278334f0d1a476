#include "occupancy_kernels/options.hpp"

#include <algorithm>

namespace tabletop::studies::occupancy_kernels {

namespace {

using O = Options;
using maps::BeamSensorParams;

// scenes, scene.* and camera.*: the synthetic scenes and their camera.
void declare_scene_and_camera(OptionSchema<O>& s) {
  s.add("scenes", {1, 100000}, "Number of synthetic scenes.", &O::scenes);
  using Sc = synth::Scene2DParams;
  s.add("scene.cols", {8, 1000}, "Grid width [cells].", &O::scene, &Sc::cols);
  s.add("scene.rows", {8, 1000}, "Grid height [cells].", &O::scene, &Sc::rows);
  s.add("scene.objects", {0, 200}, "Objects per scene (overlaps allowed).", &O::scene,
        &Sc::objects);
  s.add("scene.min_size_cells", {0.5, 500}, "Smallest semi-axis / half side of an object [cells].",
        &O::scene, &Sc::min_size_cells);
  s.add("scene.max_size_cells", {0.5, 500}, "Largest semi-axis / half side of an object [cells].",
        &O::scene, &Sc::max_size_cells);
  s.add("scene.max_aspect", {1.0, 20.0}, "Largest aspect ratio of ellipses and rectangles.",
        &O::scene, &Sc::max_aspect);
  using C = CameraOptions;
  s.add("camera.observations", {1, 100}, "Camera observations per scene, all from one position.",
        &O::camera, &C::observations);
  s.add("camera.offset_cells", {0.0, 1000},
        "Camera distance to the left of the grid's left column [cells].", &O::camera,
        &C::offset_cells);
  s.add("camera.max_heading_deg", {0.0, 89.0},
        "Viewing directions are uniform in +/- this angle about the grid's x axis [deg].",
        &O::camera, &C::max_heading_deg);
  s.add("camera.fov_deg", {1.0, 179.0}, "Horizontal field of view [deg].", &O::camera, &C::beam,
        &BeamSensorParams::fov_deg);
  s.add("camera.beam_spacing_deg", {0.01, 10.0}, "Angle between neighbouring beams [deg].",
        &O::camera, &C::beam, &BeamSensorParams::beam_spacing_deg);
  s.add("camera.range_noise_cells", {0.01, 20.0}, "Std of the Gaussian range noise [cells].",
        &O::camera, &C::beam, &BeamSensorParams::range_noise_cells);
  s.add("camera.max_range_cells", {1.0, 10000}, "Range of a beam with no return [cells].",
        &O::camera, &C::beam, &BeamSensorParams::max_range_cells);
  s.add("camera.p_hit", {0.5, 0.999},
        "Inverse sensor model: p(occ) at the measured range on the beam axis.", &O::camera,
        &C::beam, &BeamSensorParams::p_hit);
  s.add("camera.p_free", {0.001, 0.5},
        "Inverse sensor model: p(occ) in front of the hit on the beam axis.", &O::camera, &C::beam,
        &BeamSensorParams::p_free);
  s.add("camera.angular_sigma_deg", {0.001, 10.0},
        "Gaussian fall-off of the evidence away from a beam's axis [deg].", &O::camera, &C::beam,
        &BeamSensorParams::angular_sigma_deg);
}

// recorded.*: the recorded clouds and their grids.
void declare_recorded(OptionSchema<O>& s) {
  using R = RecordedOptions;
  using Grid = maps::CloudGridParams;
  recorded::add_folder_keys(s, &O::recorded, &R::folder);
  s.add("recorded.cell_size_m", {0.001, 1.0}, "Grid cell edge [m].", &O::recorded, &R::grid,
        &Grid::cell_size_m);
  s.add("recorded.min_height_m", {0.0, 1.0},
        "Points higher than this above the table are object points [m].", &O::recorded, &R::grid,
        &Grid::min_height_m);
  s.add("recorded.max_height_m", {0.01, 5.0}, "Points higher than this are ignored [m].",
        &O::recorded, &R::grid, &Grid::max_height_m);
  s.add("recorded.table_band_m", {0.0, 0.2},
        "Points within this of the plane are table surface [m].", &O::recorded, &R::grid,
        &Grid::table_band_m);
  recorded::add_plane_key(s, &O::recorded, &R::plane_inlier_distance_m);
  s.add("recorded.max_cells_per_side", {8, 5000}, "Refuse grids larger than this per side.",
        &O::recorded, &R::grid, &Grid::max_cells_per_side);
  recorded::add_folds_key(s, &O::recorded, &R::folds);
  s.add("recorded.p_point_occupied", {0.5001, 0.999},
        "Evidence of one object point for its cell's occupancy.", &O::recorded,
        &R::p_point_occupied);
  s.add("recorded.p_point_free", {0.001, 0.4999}, "Evidence of one table point (p(occ) < 0.5).",
        &O::recorded, &R::p_point_free);
}

void declare(OptionSchema<O>& s) {
  s.add_enum("source", {{"synthetic", Source::kSynthetic}, {"recorded", Source::kRecorded}},
             "Synthetic scenes with a simulated camera, or recorded table-top clouds.", &O::source);
  s.when("source", "synthetic", [&] { declare_scene_and_camera(s); });
  using G = GpOptions;
  s.add_choice("gp.kernels", gp::kernel_names(), "Covariance functions to compare.", &O::gp,
               &G::kernels);
  s.add_choice("gp.likelihood", {"probit", "logistic"}, "Likelihood of the GP classifier.", &O::gp,
               &G::likelihood);
  s.add("gp.free_samples", {1, 100000}, "Numbers of free training cells.", &O::gp,
        &G::free_samples);
  s.add("gp.max_occupied_samples", {1, 100000}, "Cap on the number of occupied training cells.",
        &O::gp, &G::max_occupied_samples);
  s.add_choice(
      "gp.sampling", {"confidence", "uniform"},
      "Training cells drawn with probability proportional to |p(occ) - 0.5|, or uniformly.", &O::gp,
      &G::sampling);
  s.add("gp.optimise",
        "Learn the hyperparameters per trial (Ceres L-BFGS on the Laplace marginal likelihood).",
        &O::gp, &G::fit, &gp::HyperFitOptions::optimise);
  s.add("gp.max_iterations", {1, 10000}, "L-BFGS iterations of the hyperparameter fit.", &O::gp,
        &G::fit, &gp::HyperFitOptions::max_iterations);
  using K = gp::KernelInit;
  s.add("gp.init.length_scale_cells", {1e-3, 1e4},
        "Initial length scale of SE, SEARD, Matern and RQ [cells].", &O::gp, &G::init,
        &K::length_scale);
  s.add("gp.init.signal_std", {1e-3, 1e3}, "Initial signal standard deviation sf.", &O::gp,
        &G::init, &K::signal_std);
  s.add("gp.init.rq_alpha", {1e-3, 1e3}, "Initial RQ shape alpha.", &O::gp, &G::init, &K::rq_alpha);
  s.add("gp.init.nn_sigma0", {1e-3, 1e3}, "Initial NN bias-weight std sigma0.", &O::gp, &G::init,
        &K::nn_sigma0);
  s.add("gp.init.nn_sigma_per_cell", {1e-5, 1e3}, "Initial NN input-weight std sigma [1/cells].",
        &O::gp, &G::init, &K::nn_sigma);
  using E = EvalOptions;
  s.add("eval.roc_points", {3, 10001}, "False-positive rates at which each ROC curve is sampled.",
        &O::eval, &E::roc_points);
  s.when("source", "synthetic", [&] {
    s.add("eval.example_scene", {0, 100000}, "Scene of the example figure (synthetic).", &O::eval,
          &E::example_scene);
  });
  s.add_choice("eval.example_kernel", gp::kernel_names(),
               "Kernel of the example figure and of the ROC-across-sample-counts figure.", &O::eval,
               &E::example_kernel);
  s.add("eval.example_free_samples", {1, 100000},
        "Free-sample count of the example figure and of the ROC-across-kernels figure.", &O::eval,
        &E::example_free_samples);
  s.when("source", "recorded", [&] { declare_recorded(s); });
}

}  // namespace

const OptionSchema<Options>& options() { return declared_once(&declare); }

std::string example_kernel(const Options& o) {
  const auto& ks = o.gp.kernels;
  return std::find(ks.begin(), ks.end(), o.eval.example_kernel) != ks.end() ? o.eval.example_kernel
                                                                            : ks.front();
}

std::int64_t example_free_samples(const Options& o) {
  const auto& fs = o.gp.free_samples;
  return std::find(fs.begin(), fs.end(), o.eval.example_free_samples) != fs.end()
             ? o.eval.example_free_samples
             : fs.front();
}

void check(const Options& o, const Params& p) {
  if (o.source == Source::kSynthetic) {
    if (o.scene.min_size_cells > o.scene.max_size_cells)
      p.fail("scene.min_size_cells", format_value(p.value("scene.min_size_cells")) +
                                         " is larger than scene.max_size_cells (" +
                                         format_value(p.value("scene.max_size_cells")) + ")");
    check_index(p, "eval.example_scene", o.eval.example_scene, o.scenes, "a scene",
                "scenes: " + std::to_string(o.scenes));
  }
  if (p.was_set("eval.example_kernel") && example_kernel(o) != o.eval.example_kernel)
    p.fail("eval.example_kernel", "'" + o.eval.example_kernel + "' is not in gp.kernels");
  if (p.was_set("eval.example_free_samples") &&
      example_free_samples(o) != o.eval.example_free_samples)
    p.fail("eval.example_free_samples",
           std::to_string(o.eval.example_free_samples) + " is not in gp.free_samples");
}

}  // namespace tabletop::studies::occupancy_kernels
