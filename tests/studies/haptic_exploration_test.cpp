// Study 2 without and through the CLI: its options and cross-key checks, the trial grid with the
// scene models as a compound factor, the start cell, an episode's bookkeeping on a tiny scene,
// the aggregation's paired table by hand, and the CI config end to end (its committed reference
// is compared in ci_reference_test.cpp).
#include <gtest/gtest.h>

#include "../cli_util.hpp"
#include "../data_root.hpp"
#include "aggregation_util.hpp"
#include "haptic_exploration/aggregate.hpp"
#include "haptic_exploration/episode.hpp"
#include "haptic_exploration/options.hpp"
#include "haptic_exploration/plan.hpp"
#include "options_util.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::studies::haptic_exploration {
namespace {

Params resolve(const std::string& yaml) { return testing::resolve_options(options(), yaml); }

std::string check_message(const std::string& yaml) {
  return testing::check_message(options(), &check, yaml);
}

TEST(HapticOptions, ParseAndCheckAcrossKeys) {
  const Options o =
      options().parse(resolve("budget: 40\nroadmap:\n  delta: 0.5\n"
                              "gp:\n  kernels: [SEARD]\neval:\n  report_steps: [20, 40]\n"));
  EXPECT_EQ(o.budget, 40);
  EXPECT_EQ(o.roadmap.delta, 0.5);
  EXPECT_EQ(o.gp.kernels, std::vector<std::string>{"SEARD"});
  EXPECT_EQ(o.strategies, (std::vector<std::string>{"stc", "prm_u1", "prm_u2", "prm_u3"}));
  EXPECT_EQ(check_message("roadmap:\n  delta: 0\n"),
            "test.yaml:2: roadmap.delta: 0 is not in (0, 1]");
  EXPECT_EQ(check_message("budget: 100\neval:\n  report_steps: [150]\n"),
            "test.yaml:3: eval.report_steps: 150 is beyond the budget (100)");
  EXPECT_EQ(check_message("eval:\n  every: 20\n  report_steps: [50]\n"),
            "test.yaml:3: eval.report_steps: 50 is not a multiple of eval.every (20)");
  EXPECT_THROW(resolve("budget: 0\n"), ConfigError);
  EXPECT_THROW(resolve("strategies: [prm_u4]\n"), ConfigError);
}

TEST(HapticPlan, ScenesByStrategiesByModels) {
  const Params p = resolve("scenes: 2\nstrategies: [stc, prm_u3]\n");
  const auto plan = make_plan(options().parse(p), p, {});
  // og, gp/SE, gp/SEARD per (scene, strategy).
  ASSERT_EQ(plan->num_trials(), 2u * 2u * 3u);
  EXPECT_EQ(plan->key_columns(),
            (std::vector<std::string>{"scene", "strategy", "model", "kernel"}));
  EXPECT_EQ(plan->trial_key(0), (std::vector<Cell>{std::int64_t{0}, std::string("stc"),
                                                   std::string("og"), std::string()}));
  EXPECT_EQ(plan->trial_key(5), (std::vector<Cell>{std::int64_t{0}, std::string("prm_u3"),
                                                   std::string("gp"), std::string("SEARD")}));
}

TEST(HapticEpisode, ScoresEveryTenStepsAndSpendsTheBudget) {
  Options o;
  o.scene.cols = o.scene.rows = 20;
  o.scene.objects = 3;
  o.budget = 30;
  o.roadmap.samples = 20;
  o.haptic.profile_readings = 300;
  const grid_scenes::GridScene gs =
      grid_scenes::synthetic_scene(o.scene, o.camera, 3, "occupancy-kernels/scene", 0);
  for (const char* name : {"stc", "prm_u3"}) {
    const EpisodeSetup setup{o, gs, &strategies().at(name), false, "", 3, 0, false};
    const Episode ep = explore_scene(setup);
    ASSERT_EQ(ep.checkpoints.size(), 4u) << name;  // steps 0, 10, 20, 30
    EXPECT_EQ(ep.checkpoints[3].step, 30);
    EXPECT_EQ(ep.checkpoints[0].path_length, 0);
    // A step either moves the finger or ends in a contact.
    const Checkpoint& last = ep.checkpoints.back();
    EXPECT_EQ(last.path_length + last.contacts, ep.steps) << name;
    EXPECT_LE(ep.false_alarms, last.contacts);
  }
  EXPECT_EQ(start_cell(gs.camera, gs.arm_anchor) % 20 < 5, true);  // beside the camera, on the left
}

TEST(HapticAggregate, PairedTestOfPrmU3ByHand) {
  harness::TrialTables tt;
  tt.trials = Table(std::vector<std::string>{"trial",
                                             "scene",
                                             "strategy",
                                             "model",
                                             "kernel",
                                             "status",
                                             "error",
                                             "auc_area_unknown",
                                             "auc_area_all",
                                             "steps",
                                             "stop",
                                             "log_ell",
                                             "log_ell1",
                                             "log_ell2",
                                             "log_sf",
                                             "path_length",
                                             "replans",
                                             "contacts",
                                             "false_alarms",
                                             "plans",
                                             "newton_per_update"});
  tt.curves = Table(std::vector<std::string>{"trial", "scene", "strategy", "model", "kernel",
                                             "step", "auc_all", "auc_unknown", "variance_sum",
                                             "latent_variance_sum", "path_length"});
  std::int64_t trial = 0;
  for (std::int64_t scene : {0, 1, 2})
    for (const char* s : {"stc", "prm_u1", "prm_u2", "prm_u3"}) {
      const double u3 = std::string(s) == "prm_u3" ? 0.1 : 0.0;
      tt.curves.add({{"trial", trial},
                     {"scene", scene},
                     {"strategy", std::string(s)},
                     {"model", std::string("og")},
                     {"kernel", std::string()},
                     {"step", std::int64_t{50}},
                     {"auc_all", 0.6 + u3 + 0.01 * scene},
                     {"auc_unknown", 0.5 + u3 + 0.01 * scene},
                     {"variance_sum", 100.0}});
      ++trial;
    }
  Options o;
  o.eval.report_steps = {50};
  o.eval.frames = 0;
  const harness::Aggregation agg = aggregate(o, tt);
  const Table& paired = testing::table_named(agg, "paired");
  ASSERT_EQ(paired.size(), 6u);  // 2 metrics x 3 baselines
  EXPECT_EQ(paired.text(0, "baseline"), "stc");
  EXPECT_NEAR(*paired.number(0, "mean_difference"), 0.1, 1e-12);
  EXPECT_EQ(*paired.number(0, "u3_wins"), 3);
  EXPECT_NEAR(*paired.number(0, "wilcoxon_p"), 0.25, 1e-12);  // 3 wins of 3: 2 / 2^3
  const Table& at = testing::table_named(agg, "at_steps");
  EXPECT_EQ(at.text(0, "panel"), "og");
  EXPECT_NEAR(*at.number(0, "mean"), 0.51, 1e-12);  // stc, auc_unknown: 0.50, 0.51, 0.52
}

TEST(HapticCi, RunsThroughTheCommand) {
  const auto dir = testing::run_ci_config("haptic-exploration", 1);
  const Table t = Table::from_csv(testing::slurp(dir / "trials.csv"), "trials.csv");
  EXPECT_EQ(t.size(), 2u * 4u * 2u);  // scenes x strategies x (og, gp SE)
  for (std::size_t r = 0; r < t.size(); ++r) {
    EXPECT_EQ(t.text(r, "status"), "ok");
    // The GP model records its hyperparameter fit's outcome and its updates' (B always factors:
    // W >= 0); the grid model has none.
    const bool gp = t.text(r, "model") == "gp";
    const std::string fit = t.text(r, "gp_fit_status");
    if (gp) {
      EXPECT_TRUE(fit == "CONVERGENCE" || fit == "NO_CONVERGENCE" || fit == "FIXED") << fit;
      EXPECT_EQ(*t.number(r, "gp_not_pd_updates"), 0.0);
      EXPECT_GE(*t.number(r, "gp_unconverged_updates"), 0.0);
      EXPECT_LE(*t.number(r, "gp_unconverged_updates"), *t.number(r, "gp_points"));
    } else {
      EXPECT_EQ(fit, "");
      EXPECT_FALSE(t.number(r, "gp_not_pd_updates").has_value());
    }
  }
  for (const char* f : {"tables/over_steps.csv", "tables/paired.csv", "example/stc_og_frames.json",
                        "example/prm_u3_gp_SE_plan.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
}

TEST(HapticCi, IsByteIdenticalAtOneAndTwoJobs) {
  EXPECT_EQ(testing::slurp(testing::run_ci_config("haptic-exploration", 1) / "trials.csv"),
            testing::slurp(testing::run_ci_config("haptic-exploration", 2) / "trials.csv"));
  EXPECT_EQ(testing::slurp(testing::run_ci_config("haptic-exploration", 1) / "curves.csv"),
            testing::slurp(testing::run_ci_config("haptic-exploration", 2) / "curves.csv"));
}

namespace fs = std::filesystem;

TEST(HapticRecorded, AMosdSceneBecomesAGridWithFootprintsAndCameraEvidence) {
  const fs::path file = tabletop::testing::test_data_root() / "mosd/learn/learn0.pcd";
  if (!fs::exists(file)) GTEST_SKIP() << "recorded data absent (" << file << "); set TABLETOP_DATA";
  const Options o;  // recorded defaults: 2 cm cells
  const grid_scenes::RecordedGridScene r = grid_scenes::load_recorded_grid_scene(
      file, o.recorded.grid, o.recorded.plane_inlier_distance_m, o.recorded.p_point_occupied,
      o.recorded.p_point_free, 2011);
  const auto& truth = r.scene.scene.occupied;
  const auto& cam = r.scene.camera;
  ASSERT_EQ(truth.size(), cam.size());
  EXPECT_GE(r.objects, 1u);
  std::size_t occupied = 0, cam_occupied = 0, cam_occupied_in_truth = 0, unknown = 0;
  for (std::size_t c = 0; c < cam.size(); ++c) {
    occupied += truth[c];
    unknown += !cam.observed(c);
    if (cam.observed(c) && cam.probability(c) > 0.5)
      ++cam_occupied, cam_occupied_in_truth += truth[c];
  }
  EXPECT_GT(occupied, 0u);
  EXPECT_LT(occupied, truth.size() / 2);  // table tops, not walls
  EXPECT_GT(unknown, 0u);                 // occluded or unseen cells to explore
  EXPECT_GT(cam_occupied, 0u);
  // The footprints line up with the camera's object cells (same table frame): most of those
  // hold labelled objects' points (the rest: unlabelled clutter).
  EXPECT_GT(2 * cam_occupied_in_truth, cam_occupied);
  // The arm starts on a cell the camera saw free.
  const std::size_t arm = start_cell(cam, r.scene.arm_anchor);
  EXPECT_TRUE(cam.observed(arm) && cam.probability(arm) < 0.5);
}

TEST(HapticRecorded, RunsOnAMosdSceneAndSaysTheTouchIsSimulated) {
  const fs::path data = tabletop::testing::test_data_root();
  if (!fs::exists(data / "mosd/learn/learn0.pcd"))
    GTEST_SKIP() << "recorded data absent (" << data << "); set TABLETOP_DATA";
  const fs::path root = testing::fresh_dir("haptic_recorded");
  const testing::CliResult r = testing::run_tabletop(
      {"run",
       (fs::path(TABLETOP_SOURCE_DIR) / "experiments/haptic-exploration/recorded.yaml").string(),
       "--out", (root / "out").string(), "--data-root", data.string(), "-q", "--set",
       "recorded.max_scenes=1", "--set", "budget=20", "--set", "eval.report_steps=[20]", "--set",
       "gp.kernels=[SE]", "--set", "strategies=[stc, prm_u3]"},
      root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path dir = root / "out/haptic-exploration/recorded";
  const Table t = Table::from_csv(testing::slurp(dir / "trials.csv"), "trials.csv");
  ASSERT_EQ(t.size(), 2u * 2u);  // strategies x (og, gp SE)
  for (std::size_t row = 0; row < t.size(); ++row) {
    EXPECT_EQ(t.text(row, "status"), "ok") << t.text(row, "error");
    EXPECT_EQ(t.text(row, "scene"), "learn0.pcd");
  }
  EXPECT_NE(testing::slurp(dir / "report.md").find("The touch is simulated"), std::string::npos);
}

}  // namespace
}  // namespace tabletop::studies::haptic_exploration
