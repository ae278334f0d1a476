// Study 3's code without the CLI: its options parse into the typed struct, its trial grid is
// scene x resolution x recognition, every predictor of its method table recovers a smooth
// surface from its samples, and its aggregation gives hand-computed numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "height_maps/aggregate.hpp"
#include "height_maps/methods.hpp"
#include "height_maps/options.hpp"
#include "height_maps/plan.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::studies::height_maps {
namespace {

Params resolve(const std::string& yaml) {
  return resolve_params_text(options().params(), yaml, "test.yaml", {});
}

TEST(HeightMapsOptions, ParseIntoTheTypedStruct) {
  const Options o =
      options().parse(resolve("scenes: 3\ngrid:\n  resolutions: [60]\nvotes:\n  backend: octomap\n"
                              "camera:\n  baseline_m: 0.12\ngp:\n  methods: [sr, nearest]\n"));
  EXPECT_EQ(o.scenes, 3);
  EXPECT_EQ(o.resolutions, std::vector<std::int64_t>{60});
  EXPECT_EQ(o.votes.backend, maps::VoxelBackend::kOctoMap);
  EXPECT_EQ(o.votes.max_height_m, 0.4);  // the study's default, not the module's 0.5
  EXPECT_EQ(o.camera.stereo.baseline_m, 0.12);
  EXPECT_EQ(o.gp.methods, (std::vector<std::string>{"sr", "nearest"}));
  EXPECT_EQ(Options().gp.methods, predictors().names());  // every predictor by default
  EXPECT_EQ(o.recorded.folder.max_scenes, 0);             // all, as in every study
  const Params bad = resolve("scenes: 2\neval:\n  example_scene: 5\n");
  EXPECT_THROW(check(options().parse(bad), bad), ConfigError);
}

TEST(HeightMapsPlan, TheGridIsScenesByResolutionsByRecognition) {
  const Params p = resolve("scenes: 2\ngrid:\n  resolutions: [40, 80]\n");
  const auto plan = make_plan(options().parse(p), p, {});
  ASSERT_EQ(plan->num_trials(), 2u * 2u * 2u);
  EXPECT_EQ(plan->key_columns(), (std::vector<std::string>{"scene", "resolution", "recognition"}));
  EXPECT_EQ(plan->trial_key(5),
            (std::vector<Cell>{std::int64_t{1}, std::int64_t{40}, std::string("with")}));
  EXPECT_EQ(plan->inner_key_columns(), std::vector<std::string>{"method"});
}

// A 16 x 16 map of 2 cm cells whose height is a gentle plane, every other cell observed.
struct PlaneProblem {
  Options o;
  FusedMap map;
  std::vector<std::size_t> train, held;
  Eigen::MatrixXd x_train, x_held;
  Eigen::VectorXd y_train;
  double height(std::size_t c) const {
    return 0.02 + 0.1 * (static_cast<double>(c % 16) + 0.5) * 0.02 +
           0.05 * (static_cast<double>(c / 16) + 0.5) * 0.02;
  }
  PlaneProblem() {
    o.gp.free_samples = 60;
    o.gp.occupied_samples = 60;
    map.cols = map.rows = 16;
    map.cell_m = 0.02;
    for (std::size_t c = 0; c < 256; ++c) {
      map.truth.push_back(height(c));
      const bool seen = (c % 16 + c / 16) % 2 == 0;
      map.known.push_back(seen);
      map.mean.push_back(seen ? height(c) : NAN);
      map.variance.push_back(seen ? 1e-6 : NAN);
      (seen ? train : held).push_back(c);
    }
    x_train = cell_centres(map, train);
    x_held = cell_centres(map, held);
    y_train.resize(static_cast<Eigen::Index>(train.size()));
    for (std::size_t k = 0; k < train.size(); ++k)
      y_train(static_cast<Eigen::Index>(k)) = height(train[k]);
  }
};

TEST(HeightMapsMethods, EveryPredictorRecoversAPlaneBetweenItsSamples) {
  PlaneProblem pp;
  Rng rc(1), ru(2);
  SubsetFit confidence(pp.o, pp.map, draw_subset(pp.o, pp.map, pp.train, true, rc));
  SubsetFit uniform(pp.o, pp.map, draw_subset(pp.o, pp.map, pp.train, false, ru));
  // Every height is above fusion.occupied_height_m (1 cm): the subset is 60 occupied cells.
  EXPECT_EQ(confidence.cells().size(), 60u);
  Problem problem{pp.o,    pp.map,    pp.train,   pp.x_train, pp.y_train,
                  pp.held, pp.x_held, confidence, uniform};
  for (const auto& name : predictors().names()) {
    const MethodOutcome mo = run_method(name, problem);
    ASSERT_EQ(mo.status, "ok") << name;
    ASSERT_EQ(mo.prediction.mean.size(), pp.held.size()) << name;
    double worst = 0;
    for (std::size_t q = 0; q < pp.held.size(); ++q)
      if (std::isfinite(mo.prediction.mean[q]))
        worst = std::max(worst, std::abs(mo.prediction.mean[q] - pp.height(pp.held[q])));
    // The plane rises 3 mm per cell; a held cell is one cell from four samples. The trivial
    // model predicts the mean height (the plane's range is 4.7 cm); nearest is off by at most
    // one cell's rise; the GPs and natural neighbours interpolate within 1 mm.
    const double tolerance = name == "trivial" ? 0.025 : name == "nearest" ? 0.0031 : 0.001;
    EXPECT_LT(worst, tolerance) << name;
    EXPECT_EQ(predictors().at(name).gp, mo.hyperparameters != nullptr) << name;
    EXPECT_EQ(predictors().at(name).gp, !mo.noisy_variance.empty()) << name;
  }
  // The two subset fits were made once each and shared.
  EXPECT_TRUE(confidence.fitted());
  EXPECT_TRUE(uniform.fitted());
}

TEST(HeightMapsMethods, WithoutObservationsTheGpsReportNoData) {
  PlaneProblem pp;
  const std::vector<std::size_t> none;
  SubsetFit confidence(pp.o, pp.map, none), uniform(pp.o, pp.map, none);
  Problem problem{pp.o,    pp.map,    pp.train,   pp.x_train, pp.y_train,
                  pp.held, pp.x_held, confidence, uniform};
  EXPECT_EQ(run_method("sr", problem).status, "no_data: no observed cells to train on");
  EXPECT_EQ(run_method("sod_uniform", problem).status, "no_data: no observed cells to train on");
  EXPECT_EQ(run_method("nearest", problem).status, "ok");
}

TEST(HeightMapsAggregate, HandMadeTrialsGiveHandComputedTables) {
  harness::TrialTables tt;
  tt.trials = Table(std::vector<std::string>{
      "trial", "scene", "resolution", "recognition", "method", "status", "error",
      "smse_pred_truth_all", "smse_pred_truth_observed", "smse_pred_obs", "smse_obs_truth",
      "msll_all", "msll_observed", "coverage"});
  for (std::int64_t s : {0, 1})
    for (const char* m : {"sr", "trivial"})
      tt.trials.add({{"trial", s},
                     {"scene", s},
                     {"resolution", std::int64_t{60}},
                     {"recognition", std::string("with")},
                     {"method", std::string(m)},
                     {"status", std::string("ok")},
                     {"smse_pred_truth_all", std::string(m) == "sr" ? 0.2 + 0.2 * s : 1.0},
                     {"msll_all", std::string(m) == "sr" ? Cell{-1.0} : Cell{}}});
  tt.timings = Table(std::vector<std::string>{"trial", "scene", "resolution", "recognition",
                                              "method", "predict_s"});
  const harness::Aggregation agg = aggregate(Options(), tt);
  const Table& summary = agg.tables[0].table;
  // sr: smse_pred_truth_all and msll_all; trivial: smse_pred_truth_all only.
  ASSERT_EQ(summary.size(), 3u);
  EXPECT_EQ(summary.text(0, "method") + "/" + summary.text(0, "metric"), "sr/smse_pred_truth_all");
  EXPECT_NEAR(*summary.number(0, "mean"), 0.3, 1e-15);
  const Table& layout = agg.tables[1].table;
  EXPECT_EQ(layout.to_csv(),
            "method,smse_all_60_with,msll_all_60_with\n"
            "sr,0.3000 ± 0.1414,-1.0000 ± 0.0000\n"
            "trivial,1.0000 ± 0.0000,\n");
}

}  // namespace
}  // namespace tabletop::studies::height_maps
