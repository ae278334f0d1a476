// Study 1's code without the CLI: its options parse into the typed struct, its trial grid
// enumerates (scene, free samples, kernel), and its aggregation gives hand-computed numbers on
// a hand-made trial table.
#include <gtest/gtest.h>

#include "aggregation_util.hpp"
#include "occupancy_kernels/aggregate.hpp"
#include "occupancy_kernels/options.hpp"
#include "occupancy_kernels/plan.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/harness/registry.hpp"

namespace tabletop::studies::occupancy_kernels {
namespace {

Params resolve(const std::string& yaml) {
  return resolve_params_text(options().params(), yaml, "test.yaml", {});
}

TEST(OccupancyOptions, ParseIntoTheTypedStruct) {
  const Options o =
      options().parse(resolve("scenes: 4\nscene:\n  cols: 40\ncamera:\n  fov_deg: 60\n"
                              "gp:\n  kernels: [SE, NN]\n  free_samples: [100]\n  optimise: false\n"
                              "  init:\n    nn_sigma_per_cell: 0.1\n"));
  EXPECT_EQ(o.source, Source::kSynthetic);
  EXPECT_EQ(o.scenes, 4);
  EXPECT_EQ(o.scene.cols, 40);
  EXPECT_EQ(o.scene.rows, 70);  // default
  EXPECT_EQ(o.camera.beam.fov_deg, 60.0);
  EXPECT_EQ(o.gp.kernels, (std::vector<std::string>{"SE", "NN"}));
  EXPECT_FALSE(o.gp.fit.optimise);
  EXPECT_EQ(o.gp.init.nn_sigma, 0.1);
  EXPECT_EQ(o.recorded.grid.max_cells_per_side, 300);  // the study's default, not the module's
  // The example falls back to the first kernel and sample count when its own are not run.
  EXPECT_EQ(example_kernel(o), "SE");
  EXPECT_EQ(example_free_samples(o), 100);
}

TEST(OccupancyOptions, CrossKeyChecksNameTheKey) {
  auto check_message = [](const std::string& yaml) {
    const Params p = resolve(yaml);
    try {
      check(options().parse(p), p);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(check_message("gp:\n  kernels: [SE]\neval:\n  example_kernel: NN\n"),
            "test.yaml:4: eval.example_kernel: 'NN' is not in gp.kernels");
  EXPECT_EQ(check_message("scenes: 2\neval:\n  example_scene: 2\n"),
            "test.yaml:3: eval.example_scene: 2 is not a scene (scenes: 2)");
  EXPECT_EQ(check_message("scene:\n  min_size_cells: 9\n"),
            "test.yaml:2: scene.min_size_cells: 9 is larger than scene.max_size_cells (8)");
}

TEST(OccupancyPlan, TheGridIsScenesByFreeSamplesByKernels) {
  const Params p = resolve(
      "scenes: 2\ngp:\n  kernels: [SE, NN, RQ]\n  free_samples: [100, 200]\n"
      "eval:\n  example_free_samples: 100\n");
  const auto plan = make_plan(options().parse(p), p, {});
  ASSERT_EQ(plan->num_trials(), 2u * 2u * 3u);
  EXPECT_EQ(plan->key_columns(), (std::vector<std::string>{"scene", "kernel", "n_free"}));
  // The kernel varies fastest, then the sample count, then the scene.
  EXPECT_EQ(plan->trial_key(0),
            (std::vector<Cell>{std::int64_t{0}, std::string("SE"), std::int64_t{100}}));
  EXPECT_EQ(plan->trial_key(4),
            (std::vector<Cell>{std::int64_t{0}, std::string("NN"), std::int64_t{200}}));
  EXPECT_EQ(plan->trial_key(11),
            (std::vector<Cell>{std::int64_t{1}, std::string("RQ"), std::int64_t{200}}));
  const auto cols = plan->result_columns();
  EXPECT_EQ(cols.front(), "n_cells");
  EXPECT_EQ(cols.back(), "log_sigma");
  EXPECT_TRUE(plan->thread_safe());
}

// Two scenes, two kernels, one sample count; kernel NN fails on scene 1.
harness::TrialTables hand_made() {
  harness::TrialTables tt;
  std::vector<std::string> cols{"trial",
                                "scene",
                                "kernel",
                                "n_free",
                                "status",
                                "error",
                                "auc_all",
                                "auc_unobserved",
                                "camera_auc_all",
                                "camera_auc_unobserved",
                                "optimizer_status",
                                "laplace_converged"};
  for (const auto& h : hyperparameter_columns()) cols.push_back(h);
  tt.trials = Table(cols);
  auto add = [&](std::int64_t trial, std::int64_t scene, const char* kernel, const char* status,
                 Cell all, Cell un, Cell cam_all, const char* opt) {
    tt.trials.add({{"trial", trial},
                   {"scene", scene},
                   {"kernel", std::string(kernel)},
                   {"n_free", std::int64_t{100}},
                   {"status", std::string(status)},
                   {"auc_all", all},
                   {"auc_unobserved", un},
                   {"camera_auc_all", cam_all},
                   {"camera_auc_unobserved", 0.5},
                   {"optimizer_status", std::string(opt)},
                   {"laplace_converged", std::int64_t{1}},
                   {"log_sf", 0.25 * static_cast<double>(trial)}});
  };
  add(0, 0, "SE", "ok", 0.9, 0.8, 0.7, "CONVERGENCE");
  add(1, 0, "NN", "ok", 0.8, 0.6, 0.7, "NO_CONVERGENCE");
  add(2, 1, "SE", "ok", 0.7, 0.6, 0.6, "CONVERGENCE");
  add(3, 1, "NN", "error", Cell{}, Cell{}, Cell{}, "");
  tt.curves = Table(std::vector<std::string>{"trial", "scene", "kernel", "n_free", "method",
                                             "subset", "fpr", "tpr"});
  for (std::int64_t trial : {0, 2})
    for (double fpr : {0.0, 1.0})
      tt.curves.add_row({trial, trial / 2, std::string("SE"), std::int64_t{100}, std::string("SE"),
                         std::string("all"), fpr,
                         fpr == 0 ? 0.1 * static_cast<double>(trial) : 1.0});
  tt.timings =
      Table(std::vector<std::string>{"trial", "scene", "kernel", "n_free", "fit_s", "predict_s"});
  return tt;
}

using testing::table_named;

TEST(OccupancyAggregate, HandMadeTrialsGiveHandComputedTables) {
  Options o;
  o.gp.kernels = {"SE", "NN"};
  o.gp.free_samples = {100};
  const harness::Aggregation agg = aggregate(o, hand_made());
  const Table& auc = table_named(agg, "auc");
  // Rows: (SE, NN, camera) x (all, unobserved).
  ASSERT_EQ(auc.size(), 6u);
  EXPECT_EQ(auc.text(0, "method") + "/" + auc.text(0, "subset"), "SE/all");
  EXPECT_NEAR(*auc.number(0, "mean"), 0.8, 1e-15);
  EXPECT_EQ(*auc.number(1, "n"), 1);  // NN failed on scene 1
  EXPECT_EQ(auc.text(2, "method"), "camera");
  EXPECT_NEAR(*auc.number(2, "mean"), 0.65, 1e-15);  // the camera of SE's trials
  const Table& layout = table_named(agg, "kernel_table");
  EXPECT_EQ(layout.text(0, "free_100"), "0.700 ± 0.141");  // SE: 0.8, 0.6
  EXPECT_EQ(layout.text(1, "free_100"), "0.600 ± 0.000");
  const Table& cam = table_named(agg, "camera_vs_gp");
  // SE over all cells: differences 0.2, 0.1 -> mean 0.15, both scenes won.
  EXPECT_NEAR(*cam.number(0, "mean_difference"), 0.15, 1e-15);
  EXPECT_EQ(*cam.number(0, "gp_wins"), 2);
  const Table& pairs = table_named(agg, "paired_kernels");
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(*pairs.number(0, "n_pairs"), 1);  // only scene 0 has both kernels
  EXPECT_NEAR(*pairs.number(0, "median_difference"), 0.2, 1e-15);
  const Table& opt = table_named(agg, "optimizer");
  EXPECT_EQ(opt.to_csv(),
            "kernel,n_free,trials,ok,convergence,no_convergence,failure,laplace_not_converged\n"
            "SE,100,2,2,2,0,0,0\nNN,100,2,1,0,1,0,0\n");
  const Table& hyp = table_named(agg, "hyperparameters");
  ASSERT_EQ(hyp.size(), 2u);
  EXPECT_EQ(hyp.text(0, "parameter"), "log_sf");
  EXPECT_NEAR(*hyp.number(0, "mean"), 0.25, 1e-15);  // SE: 0 and 0.5
  const Table& roc = table_named(agg, "roc_mean");
  ASSERT_EQ(roc.size(), 2u);
  EXPECT_NEAR(*roc.number(0, "tpr"), 0.1, 1e-15);  // (0 + 0.2) / 2 at fpr 0
  EXPECT_EQ(*roc.number(1, "tpr"), 1.0);
  // Figures: both ROC figures, the box, the bars and the synthetic example.
  EXPECT_EQ(agg.figures.size(), 5u);
}

}  // namespace
}  // namespace tabletop::studies::occupancy_kernels
