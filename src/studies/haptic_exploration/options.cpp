#include "haptic_exploration/options.hpp"

namespace tabletop::studies::haptic_exploration {
namespace {

using O = Options;

void declare_exploration(OptionSchema<O>& s) {
  s.add_choice("strategies", strategy_names(),
               "Exploration strategies: spanning-tree coverage (stc), and the roadmap with the "
               "variance (prm_u1), the variance-distance trade-off (prm_u2) or the discounted "
               "variance along the path (prm_u3).",
               &O::strategies);
  s.add_choice("models", {"og", "gp"},
               "Scene models: the occupancy grid alone (og), or the GP-predicted map (gp, with "
               "every kernel of gp.kernels).",
               &O::models);
  s.add("budget", {1, 100000}, "Measurement steps (finger moves) per trial.", &O::budget);
  using R = explore::RoadmapParams;
  s.add("roadmap.samples", {1, 10000}, "Roadmap nodes drawn by predictive variance.", &O::roadmap,
        &R::samples);
  s.add("roadmap.connect_radius_cells", {1.0, 1000.0},
        "Nodes whose shortest 4-connected path through traversable cells is at most this "
        "long are joined, the path being the edge [cells of path].",
        &O::roadmap, &R::connect_radius);
  s.add("roadmap.neighbours", {0, 1000},
        "Each node is also joined to this many nearest nodes, however far (keeps the arm "
        "connected when no node lies within the radius).",
        &O::roadmap, &R::neighbours);
  s.add("roadmap.alpha", {0.0, 1.0}, "U2: the weight of the variance against the distance.",
        &O::roadmap, &R::alpha);
  s.add("roadmap.delta", {0.0, 1.0}, "U3: the discount per path cell, in (0, 1].", &O::roadmap,
        &R::delta);
}

void declare_haptic(OptionSchema<O>& s) {
  using H = explore::HapticParams;
  using N = explore::TactileNoiseParams;
  s.add("haptic.profile_readings", {154, 1000000},
        "No-contact readings the noise profile is learned from (more than the 152 taxels).",
        &O::haptic, &H::profile_readings);
  s.add("haptic.false_alarm", {1e-9, 0.5},
        "Contact false-alarm rate of a no-contact reading; sets phi.", &O::haptic, &H::false_alarm);
  s.add("haptic.p_contact_occupied", {0.5, 1.0},
        "p(contact | occupied) of the map update (eq. 4.5).", &O::haptic, &H::p_contact_occupied);
  s.add("haptic.noise.baseline", {0.0, 1e6}, "Mean no-contact reading [counts].", &O::haptic,
        &H::noise, &N::baseline);
  s.add("haptic.noise.bias_std", {0.0, 1e6}, "Spread of the taxels' baseline offsets [counts].",
        &O::haptic, &H::noise, &N::bias_std);
  s.add("haptic.noise.noise_std", {1e-6, 1e6}, "Per-reading noise of a taxel [counts].", &O::haptic,
        &H::noise, &N::noise_std);
  s.add("haptic.noise.correlation", {0.0, 0.95},
        "Correlation of neighbouring taxels' noise (rho^Manhattan distance).", &O::haptic,
        &H::noise, &N::correlation);
  s.add("haptic.noise.edge_pressure", {0.0, 1e6},
        "Peak pressure of a touched edge [counts], times a uniform factor in [0.5, 1.5].",
        &O::haptic, &H::noise, &N::edge_pressure);
  s.add("haptic.noise.edge_width", {0.1, 10.0},
        "Gaussian half width of an edge's pressure line [taxels].", &O::haptic, &H::noise,
        &N::edge_width);
}

void declare_recorded(OptionSchema<O>& s) {
  using R = RecordedOptions;
  grid_scenes::add_cloud_grid_keys<R>(s, &O::recorded);
  grid_scenes::add_point_evidence_keys<R>(s, &O::recorded);
}

void declare(OptionSchema<O>& s) {
  s.add_enum("source", {{"synthetic", Source::kSynthetic}, {"recorded", Source::kRecorded}},
             "Study 1's synthetic scenes with the simulated camera, or recorded table-top clouds "
             "with object labels (mOSD; the touch is simulated on the labelled footprints).",
             &O::source);
  s.when("source", "synthetic", [&] {
    s.add("scenes", {1, 100000}, "Number of synthetic scenes (study 1's scenes of the same seed).",
          &O::scenes);
    grid_scenes::add_scene_keys(s, &O::scene);
    grid_scenes::add_camera_keys(s, &O::camera);
  });
  s.when("source", "recorded", [&] { declare_recorded(s); });
  declare_exploration(s);
  declare_haptic(s);
  using G = GpOptions;
  s.add_choice("gp.kernels", {"SE", "SEARD"}, "Covariance functions of the GP model.", &O::gp,
               &G::kernels);
  s.add_choice("gp.likelihood", {"probit", "logistic"}, "Likelihood of the GP classifier.", &O::gp,
               &G::likelihood);
  s.add("gp.free_samples", {1, 100000}, "Free camera cells in the initial training set.", &O::gp,
        &G::free_samples);
  s.add("gp.max_occupied_samples", {1, 100000},
        "Cap on the occupied camera cells in the initial training set.", &O::gp,
        &G::max_occupied_samples);
  s.add_choice(
      "gp.sampling", {"confidence", "uniform"},
      "Camera training cells drawn with probability proportional to |p(occ) - 0.5|, or uniformly.",
      &O::gp, &G::sampling);
  s.add("gp.optimise",
        "Learn the hyperparameters once on the camera's training cells (then they are kept).",
        &O::gp, &G::fit, &gp::HyperFitOptions::optimise);
  s.add("gp.max_iterations", {1, 10000}, "L-BFGS iterations of that fit.", &O::gp, &G::fit,
        &gp::HyperFitOptions::max_iterations);
  grid_scenes::add_kernel_init_keys(s, &O::gp, &G::init);
  using E = EvalOptions;
  s.add("eval.every", {1, 100000}, "Steps between two scores of the map.", &O::eval, &E::every);
  s.add("eval.report_steps", {0, 100000},
        "Step counts of the tables and paired tests (multiples of eval.every, up to budget).",
        &O::eval, &E::report_steps);
  s.add("eval.example_scene", {0, 100000},
        "Scene of the plan snapshots and map frames (recorded: the index in the folder's file "
        "order).",
        &O::eval, &E::example_scene);
  s.add("eval.frames", {0, 100}, "Map frames of the example scene (0: none).", &O::eval,
        &E::frames);
}

}  // namespace

const OptionSchema<Options>& options() { return declared_once(&declare); }

void check(const Options& o, const Params& p) {
  if (!(o.roadmap.delta > 0))
    p.fail("roadmap.delta", format_value(p.value("roadmap.delta")) + " is not in (0, 1]");
  for (auto step : o.eval.report_steps) {
    if (step > o.budget)
      p.fail("eval.report_steps",
             std::to_string(step) + " is beyond the budget (" + std::to_string(o.budget) + ")");
    if (step % o.eval.every != 0)
      p.fail("eval.report_steps", std::to_string(step) + " is not a multiple of eval.every (" +
                                      std::to_string(o.eval.every) + ")");
  }
  if (o.source == Source::kSynthetic)
    check_index(p, "eval.example_scene", o.eval.example_scene, o.scenes, "a scene",
                "scenes: " + std::to_string(o.scenes));
}

}  // namespace tabletop::studies::haptic_exploration
