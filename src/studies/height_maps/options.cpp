#include "height_maps/options.hpp"

namespace tabletop::studies::height_maps {

namespace {

using O = Options;

// exploration.*: the haptic height measurements and the planner that chooses them.
void declare_exploration(OptionSchema<O>& s) {
  using E = ExplorationOptions;
  using R = explore::RoadmapParams;
  s.add("exploration.budget", {1, 100000}, "Haptic height measurements per trial.", &O::exploration,
        &E::budget);
  s.add("exploration.every", {1, 100000},
        "Every method re-predicts the map after this many measurements.", &O::exploration,
        &E::every);
  s.add("exploration.haptic_std_m", {1e-5, 0.1},
        "Std of a haptic height measurement (R3 = its square) [m].", &O::exploration,
        &E::haptic_std_m);
  s.add("exploration.roadmap.samples", {1, 10000}, "Roadmap nodes drawn by predictive variance.",
        &O::exploration, &E::roadmap, &R::samples);
  s.add("exploration.roadmap.connect_radius_cells", {1.0, 1000.0},
        "Nodes closer than this are joined [cells].", &O::exploration, &E::roadmap,
        &R::connect_radius);
  s.add("exploration.roadmap.neighbours", {0, 1000},
        "Each node is also joined to this many nearest nodes, however far.", &O::exploration,
        &E::roadmap, &R::neighbours);
  s.add("exploration.roadmap.delta", {0.0, 1.0}, "U3: the discount per path cell, in (0, 1].",
        &O::exploration, &E::roadmap, &R::delta);
}

void declare(OptionSchema<O>& s) {
  s.add_enum("source", {{"synthetic", Source::kSynthetic}, {"recorded", Source::kRecorded}},
             "Synthetic table tops, or recorded clouds scored on held-out observed cells.",
             &O::source);
  s.when("source", "synthetic", [&] {
    s.add_enum("mode", {{"prediction", Mode::kPrediction}, {"exploration", Mode::kExploration}},
               "Predict the camera's map once (prediction), or explore it by haptic height "
               "measurements chosen by the roadmap with U3, re-predicting every "
               "exploration.every measurements (exploration; study 2's planner).",
               &O::mode);
    s.add("scenes", {1, 100000}, "Number of synthetic scenes.", &O::scenes);
    using Sc = SceneOptions;
    s.add("scene.table_size_m", {0.1, 10.0}, "Side of the square table [m].", &O::scene,
          &Sc::table_size_m);
    s.add("scene.objects", {0, 100}, "Objects per scene (boxes and cylinders, overlaps allowed).",
          &O::scene, &Sc::objects);
    s.add("scene.p_cylinder", {0.0, 1.0}, "Probability that an object is a cylinder.", &O::scene,
          &Sc::p_cylinder);
    s.add("grid.resolutions", {8, 2000}, "Cells per side of the height map.", &O::resolutions);
    using C = CameraOptions;
    s.add("camera.observations", {1, 20},
          "Stereo observations per scene, each fixating a random object.", &O::camera,
          &C::observations);
    s.add("camera.baseline_m", {0.01, 1.0}, "Stereo baseline [m].", &O::camera, &C::stereo,
          &synth::StereoParams::baseline_m);
    s.add("camera.disparity_noise_px", {0.0, 10.0}, "Std of the Gaussian disparity noise [px].",
          &O::camera, &C::stereo, &synth::StereoParams::disparity_noise_px);
    s.add("camera.cloud_stride", {1, 64},
          "Use every k-th pixel of each depth image (in both directions). 1 is the protocol's "
          "dense stereo; larger strides are for speed, and leave most surface voxels hit once "
          "(one hit, log-odds 0.85, does not pass l_occ = 0.85).",
          &O::camera, &C::cloud_stride);
  });
  s.when("mode", "exploration", [&] { declare_exploration(s); });
  using V = maps::VoxelVoteParams;
  s.add("votes.l_free", {-10.0, 0.0}, "Voxel log-odds below this vote free (-1).", &O::votes,
        &V::l_free);
  s.add("votes.l_occ", {0.0, 10.0}, "Voxel log-odds above this vote occupied (+1).", &O::votes,
        &V::l_occ);
  s.add("votes.max_height_m", {0.05, 5.0}, "Top of the voxel columns [m].", &O::votes,
        &V::max_height_m);
  s.add_enum("votes.backend",
             {{"dense", maps::VoxelBackend::kDense}, {"octomap", maps::VoxelBackend::kOctoMap}},
             "Voxel log-odds: OctoMap's insertPointCloud update applied to a dense block over "
             "the voted columns (identical leaves, much faster), or the OctoMap octree itself.",
             &O::votes, &V::backend);
  using F = FusionOptions;
  s.add("fusion.sigma1_m", {1e-4, 1.0}, "Stereo height std at cost 1 (R1 = c sigma1^2) [m].",
        &O::fusion, &F::sigma1_m);
  s.when("source", "synthetic", [&] {
    s.add_choice("fusion.recognition", {"without", "with"},
                 "Fuse the recognition virtual sensor (RANSAC pose of each fixated object, "
                 "known shape) or not.",
                 &O::fusion, &F::recognition);
    s.add("fusion.sigma2_m", {1e-4, 1.0},
          "Recognition height std scale (R2 = sqrt(p (1 - p)) sigma2^2) [m].", &O::fusion,
          &F::sigma2_m);
    s.add("fusion.footprint_sigma_m", {1e-4, 0.1},
          "Std of the recognition footprint's blur (point and pose errors) [m].", &O::fusion,
          &F::footprint_sigma_m);
  });
  s.add("fusion.occupied_height_m", {0.0, 1.0},
        "A fused height above this counts as occupied for sampling [m].", &O::fusion,
        &F::occupied_height_m);
  using G = GpOptions;
  s.add_choice("gp.methods", method_names(), "Predictors to compare.", &O::gp, &G::methods);
  s.add("gp.free_samples", {1, 100000}, "Free (table) cells in the training subset.", &O::gp,
        &G::free_samples);
  s.add("gp.occupied_samples", {1, 100000}, "Occupied cells in the training subset.", &O::gp,
        &G::occupied_samples);
  s.add("gp.init.length_scale_m", {1e-4, 10.0}, "Initial SE length scale [m].", &O::gp,
        &G::init_length_scale_m);
  s.add("gp.init.signal_std_m", {1e-4, 10.0}, "Initial SE signal std [m].", &O::gp,
        &G::init_signal_std_m);
  s.add("gp.init.noise_std_m", {1e-5, 1.0}, "Initial noise std [m].", &O::gp, &G::init_noise_std_m);
  s.add("gp.max_iterations", {1, 10000}, "L-BFGS iterations of the hyperparameter fit.", &O::gp,
        &G::max_iterations);
  s.add("gp.compact_support_factor", {0.5, 20.0},
        "Support radius of the compact kernel in learned SE length scales.", &O::gp,
        &G::compact_support_factor);
  s.add("gp.grid_spacing", {0.1, 10.0},
        "fitc_grid: spacing of the inducing grid in learned SE length scales.", &O::gp,
        &G::grid_spacing);
  s.add("gp.grid_max_per_axis", {2, 128},
        "fitc_grid: at most this many inducing inputs per axis (the grid has its square).", &O::gp,
        &G::grid_max_per_axis);
  s.add("gp.compact_variance", "Compute the compact GP's predictive variance (slow on large maps).",
        &O::gp, &G::compact_variance);
  s.when("source", "synthetic", [&] {
    s.add("eval.example_scene", {0, 100000}, "Scene of the example figure.", &O::example_scene);
  });
  s.when("source", "recorded", [&] {
    using R = RecordedOptions;
    recorded::add_folder_keys(s, &O::recorded, &R::folder);
    recorded::add_file_key(s, &O::recorded, &R::folder);
    s.add("recorded.cell_size_m", {0.001, 0.1}, "Height-map cell edge [m].", &O::recorded,
          &R::cell_size_m);
    recorded::add_folds_key(s, &O::recorded, &R::folds);
    recorded::add_shadow_keys(s, &O::recorded, &R::shadow);
    recorded::add_plane_key(s, &O::recorded, &R::plane_inlier_distance_m);
  });
}

}  // namespace

const OptionSchema<Options>& options() { return declared_once(&declare); }

void check(const Options& o, const Params& p) {
  if (o.source == Source::kSynthetic)
    check_index(p, "eval.example_scene", o.example_scene, o.scenes, "a scene",
                "scenes: " + std::to_string(o.scenes));
  if (o.mode == Mode::kExploration) {
    if (!(o.exploration.roadmap.delta > 0))
      p.fail("exploration.roadmap.delta",
             format_value(p.value("exploration.roadmap.delta")) + " is not in (0, 1]");
    if (o.exploration.budget % o.exploration.every != 0)
      p.fail("exploration.budget", std::to_string(o.exploration.budget) +
                                       " is not a multiple of exploration.every (" +
                                       std::to_string(o.exploration.every) + ")");
  }
}

}  // namespace tabletop::studies::height_maps
