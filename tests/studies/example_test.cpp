// The template study, tested the way a new study should be: its options, its trial grid, every
// method of its table on an analytic case, its aggregation on hand-made trials, and its CI
// config through the `tabletop` command (the committed reference is compared in
// ci_reference_test.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "../cli_util.hpp"
#include "aggregation_util.hpp"
#include "example/aggregate.hpp"
#include "example/methods.hpp"
#include "example/options.hpp"
#include "example/plan.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::studies::example {
namespace {

Params resolve(const std::string& yaml) {
  return resolve_params_text(options().params(), yaml, "test.yaml", {});
}

TEST(ExampleOptions, ParseIntoTheTypedStructAndCheckAcrossKeys) {
  const Options o = options().parse(resolve("scenes: 3\nprofile:\n  cells: 40\nmethods: [gp]\n"));
  EXPECT_EQ(o.scenes, 3);
  EXPECT_EQ(o.profile.cells, 40);
  EXPECT_EQ(o.profile.boxes, 3);  // default
  EXPECT_EQ(o.methods, std::vector<std::string>{"gp"});
  const Params p = resolve("camera_heights_m: [0.1, 0.6]\n");
  try {
    check(options().parse(p), p);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "test.yaml:1: camera_heights_m: 0.1 is not above profile.max_height_m (0.2)");
  }
}

TEST(ExamplePlan, TheGridIsScenesByCameraHeights) {
  const Params p = resolve("scenes: 2\ncamera_heights_m: [0.3, 0.6, 0.9]\n");
  const auto plan = make_plan(options().parse(p), p, {});
  ASSERT_EQ(plan->num_trials(), 6u);
  EXPECT_EQ(plan->key_columns(), (std::vector<std::string>{"scene", "camera_height_m"}));
  EXPECT_EQ(plan->trial_key(5), (std::vector<Cell>{std::int64_t{1}, 0.9}));
  // A trial scores every method; raising the camera only relaxes each line of sight, so the
  // same profile is seen at least as well from higher up.
  const auto low = plan->run_trial(0), high = plan->run_trial(2);
  ASSERT_EQ(low.rows.size(), 3u);
  // A row's cells: method, n_cells, n_seen, ... (the inner key, then the results).
  const auto n_seen = [](const harness::TrialOutput& o) {
    return std::get<std::int64_t>(o.rows[0][2]);
  };
  EXPECT_GE(n_seen(high), n_seen(low));
  EXPECT_LT(n_seen(low), std::get<std::int64_t>(low.rows[0][1]));  // 0.3 m: boxes hide cells
}

TEST(ExampleMethods, ALineIsRecoveredBetweenItsSamples) {
  // Heights on a line, seen at every other cell: linear interpolation is exact; nearest is off
  // by at most half a sample spacing's rise; the GP interpolates within 1 mm.
  Eigen::VectorXd x(10), y(10), q(9);
  for (int k = 0; k < 10; ++k) x(k) = 0.1 * k, y(k) = 0.02 + 0.1 * x(k);
  for (int k = 0; k < 9; ++k) q(k) = 0.05 + 0.1 * k;
  const auto lin = methods().at("linear")(x, y, q);
  const auto near = methods().at("nearest")(x, y, q);
  const auto gp = methods().at("gp")(x, y, q);
  for (int k = 0; k < 9; ++k) {
    const double truth = 0.02 + 0.1 * q(k);
    EXPECT_NEAR(lin[k], truth, 1e-15);
    EXPECT_NEAR(near[k], truth, 0.005 + 1e-12);
    EXPECT_NEAR(gp[k], truth, 1e-3);
  }
}

TEST(ExampleAggregate, HandMadeTrialsGiveHandComputedTables) {
  harness::TrialTables tt;
  tt.trials = Table(std::vector<std::string>{"trial", "scene", "camera_height_m", "method",
                                             "status", "error", "rmse_hidden_m", "rmse_all_m"});
  tt.trials.add({{"trial", std::int64_t{0}},
                 {"scene", std::int64_t{0}},
                 {"camera_height_m", 0.3},
                 {"method", std::string("gp")},
                 {"status", std::string("ok")},
                 {"rmse_hidden_m", 0.02},
                 {"rmse_all_m", 0.01}});
  tt.trials.add({{"trial", std::int64_t{1}},
                 {"scene", std::int64_t{1}},
                 {"camera_height_m", 0.3},
                 {"method", std::string("gp")},
                 {"status", std::string("ok")},
                 {"rmse_hidden_m", 0.04},
                 {"rmse_all_m", 0.03}});
  tt.timings = Table(std::vector<std::string>{"trial", "method", "predict_s"});
  const harness::Aggregation agg = aggregate(Options(), tt);
  const Table& s = testing::table_named(agg, "summary");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(*s.number(0, "mean"), 0.03, 1e-15);
  EXPECT_EQ(s.text(1, "metric"), "rmse_all_m");
  EXPECT_EQ(agg.figures.size(), 1u);
}

TEST(ExampleCi, RunsThroughTheCommand) {
  const auto dir = testing::run_ci_config("example", 1);
  const Table t = Table::from_csv(testing::slurp(dir / "trials.csv"), "trials.csv");
  EXPECT_EQ(t.size(), 4u * 2u * 3u);  // scenes x camera heights x methods
  for (std::size_t r = 0; r < t.size(); ++r) EXPECT_EQ(t.text(r, "status"), "ok");
  EXPECT_TRUE(std::filesystem::exists(dir / "tables/summary.csv"));
}

}  // namespace
}  // namespace tabletop::studies::example
