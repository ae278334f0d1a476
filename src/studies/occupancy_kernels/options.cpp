#include "occupancy_kernels/options.hpp"

#include <algorithm>

namespace tabletop::studies::occupancy_kernels {

namespace {

using O = Options;

// scenes, scene.* and camera.*: the synthetic scenes and their camera.
void declare_scene_and_camera(OptionSchema<O>& s) {
  s.add("scenes", {1, 100000}, "Number of synthetic scenes.", &O::scenes);
  grid_scenes::add_scene_keys(s, &O::scene);
  grid_scenes::add_camera_keys(s, &O::camera);
}

// recorded.*: the recorded clouds and their grids.
void declare_recorded(OptionSchema<O>& s) {
  using R = RecordedOptions;
  grid_scenes::add_cloud_grid_keys<R>(s, &O::recorded);
  recorded::add_folds_key(s, &O::recorded, &R::folds);
  recorded::add_shadow_keys(s, &O::recorded, &R::shadow);
  grid_scenes::add_point_evidence_keys<R>(s, &O::recorded);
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
  grid_scenes::add_kernel_init_keys(s, &O::gp, &G::init);
  using E = EvalOptions;
  s.add("eval.roc_points", {3, 10001}, "False-positive rates at which each ROC curve is sampled.",
        &O::eval, &E::roc_points);
  s.when("source", "synthetic", [&] {
    s.add("eval.example_scene", {0, 100000}, "Scene of the example figure (synthetic).", &O::eval,
          &E::example_scene);
  });
  s.when("source", "recorded", [&] {
    s.add("eval.example_cloud",
          "Cloud of the map figure, by file name (e.g. scene_01.pcd); empty: the first.", &O::eval,
          &E::example_cloud);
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
