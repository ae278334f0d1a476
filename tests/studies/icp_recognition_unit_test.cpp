// Study 6's code without the CLI: options, the target table, the condition labels, and the
// aggregation (recognition by lowest error, merged classes, pose rates) on hand-made trials.
#include <gtest/gtest.h>

#include "aggregation_util.hpp"
#include "icp_recognition/aggregate.hpp"
#include "icp_recognition/methods.hpp"
#include "icp_recognition/options.hpp"
#include "icp_recognition/plan.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::studies::icp_recognition {
namespace {

Params resolve(const std::string& yaml) {
  return resolve_params_text(options().params(), yaml, "test.yaml", {});
}

TEST(IcpOptions, ParseIntoTheTypedStruct) {
  const Options o = options().parse(resolve(
      "objects: [can]\nicp:\n  max_iterations: 7\nsweep:\n  run: true\n  shift_m: [0.01]\n"));
  EXPECT_EQ(o.targets, (std::vector<std::string>{"original", "completed", "weighted"}));
  EXPECT_EQ(o.icp.max_iterations, 7);
  EXPECT_TRUE(o.sweep.run);
  EXPECT_EQ(o.sweep.shift_m, std::vector<double>{0.01});
  // The sweep's poses apply only when it runs.
  EXPECT_THROW(resolve("sweep:\n  yaw_deg: [10]\n"), ConfigError);
  EXPECT_THROW(resolve("source: recorded\nmodel:\n  points: 10\n"), ConfigError);
}

TEST(IcpPlan, ConditionLabels) {
  EXPECT_EQ(condition_label(0), "gt");
  EXPECT_EQ(condition_label(45), "+45");
  EXPECT_EQ(condition_label(-2.5), "-2.5");
}

TEST(IcpMethods, TargetsShareTheCompletedSubsetAndWeighByPlausibility) {
  shape::Completion c;
  c.original = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)};
  c.points = {c.original[0], c.original[1], Eigen::Vector3d(2, 0, 0)};
  c.plausibility = {0.9, 0.9, 0.4};
  const std::vector<std::size_t> orig{1}, comp{0, 2};
  const TargetSource src{c, orig, comp};
  const Target o = targets().at("original")(src);
  ASSERT_EQ(o.points.size(), 1u);
  EXPECT_EQ(o.points[0].x(), 1.0);
  EXPECT_TRUE(o.weights.empty());
  const Target w = targets().at("weighted")(src);
  EXPECT_EQ(w.points.size(), 2u);
  EXPECT_EQ(w.weights, (std::vector<double>{0.9, 0.4}));
  EXPECT_TRUE(targets().at("completed")(src).weights.empty());
}

// Two views (can, can_lying) x two models x one target, from the true pose.
harness::TrialTables hand_made() {
  harness::TrialTables tt;
  tt.trials = Table(std::vector<std::string>{"trial", "object", "orientation_deg", "target", "init",
                                             "model", "status", "error", "init_kind", "true_model",
                                             "mse_m2", "rot_err_deg", "trans_err_m", "add_m",
                                             "adds_m", "diameter_m", "pose_ok"});
  auto add = [&](std::int64_t trial, const char* object, const char* model, double mse, bool truth,
                 double adds) {
    tt.trials.add({{"trial", trial},
                   {"object", std::string(object)},
                   {"orientation_deg", 0.0},
                   {"target", std::string("original")},
                   {"init", std::string("gt")},
                   {"model", std::string(model)},
                   {"status", std::string("ok")},
                   {"init_kind", std::string("condition")},
                   {"true_model", std::int64_t{truth}},
                   {"mse_m2", mse},
                   {"rot_err_deg", truth ? Cell{1.0} : Cell{}},
                   {"trans_err_m", truth ? Cell{0.001} : Cell{}},
                   {"add_m", truth ? Cell{adds * 2} : Cell{}},
                   {"adds_m", truth ? Cell{adds} : Cell{}},
                   {"diameter_m", 0.1},
                   {"pose_ok", truth ? Cell{std::int64_t{adds < 0.01}} : Cell{}}});
  };
  add(0, "can", "can", 1e-6, true, 0.002);  // recognised
  add(0, "can", "can_lying", 2e-6, false, 0);
  add(1, "can_lying", "can", 1e-6, false, 0);  // recognised as its upright variant
  add(1, "can_lying", "can_lying", 3e-6, true, 0.02);
  return tt;
}

using testing::table_named;

TEST(IcpAggregate, RecognitionByLowestErrorWithMergedVariants) {
  Options o;
  o.init_yaw_deg = {0};
  const harness::Aggregation agg = aggregate(o, hand_made());
  const Table& rec = table_named(agg, "recognition");
  ASSERT_EQ(rec.size(), 1u);
  EXPECT_EQ(*rec.number(0, "correct"), 1);  // can_lying was taken for can
  EXPECT_EQ(*rec.number(0, "n"), 2);
  EXPECT_EQ(*rec.number(0, "correct_merged"), 2);  // but an object and its variant are one
  EXPECT_EQ(table_named(agg, "recognition_table").to_csv(), "init,original\ngt,1\n");
  EXPECT_EQ(table_named(agg, "confusion").to_csv(),
            "target,init,true_object,predicted,count\n"
            "original,gt,can,can,1\noriginal,gt,can_lying,can,1\n");
  const Table& pose = table_named(agg, "pose");
  ASSERT_EQ(pose.size(), 1u);
  EXPECT_NEAR(*pose.number(0, "mse_mm2_mean"), 2.0, 1e-9);  // (1 + 3) / 2 mm^2
  EXPECT_EQ(*pose.number(0, "pose_ok"), 1);                 // ADD-S 2 mm < 10 mm; 20 mm is not
  EXPECT_EQ(*pose.number(0, "add_ok"), 1);                  // ADD 4 mm < 10 mm; 40 mm is not
  EXPECT_EQ(*pose.number(0, "rate"), 0.5);
  // Wilson 95% interval of 1 of 2: 0.0945 .. 0.9055.
  EXPECT_NEAR(*pose.number(0, "rate_ci95_low"), 0.0945, 1e-4);
  EXPECT_NEAR(*pose.number(0, "rate_ci95_high"), 0.9055, 1e-4);
}

}  // namespace
}  // namespace tabletop::studies::icp_recognition
