// Study 7's code without the CLI: options, the training-set and model tables, the trial grid
// and the aggregation's layouts on hand-made trials.
#include <gtest/gtest.h>

#include "aggregation_util.hpp"
#include "shape_context/aggregate.hpp"
#include "shape_context/methods.hpp"
#include "shape_context/options.hpp"
#include "shape_context/plan.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::studies::shape_context {
namespace {

using testing::table_named;

Params resolve(const std::string& yaml) {
  return resolve_params_text(options().params(), yaml, "test.yaml", {});
}

TEST(ShapeContextOptions, ParseIntoTheTypedStruct) {
  const Options o = options().parse(resolve(
      "models: [SCSVM, OrigLog]\nwindow_radii: [0, 2]\nsvm:\n  folds: 3\ntest_images: jacquard\n"));
  EXPECT_EQ(o.models, (std::vector<std::string>{"SCSVM", "OrigLog"}));
  EXPECT_EQ(o.shape_context.window_radii, (std::vector<int>{0, 2}));
  EXPECT_EQ(o.svm.folds, 3);
  EXPECT_EQ(o.svm.log2_c, (std::vector<double>{-3, -1, 1, 3, 5, 7}));  // the study's grid
  EXPECT_EQ(o.test_images, TestImages::kJacquard);
  EXPECT_THROW(resolve("test_images: jacquard\nimages:\n  test_per_class: 3\n"), ConfigError);
  const Params bad = resolve("robust:\n  levels: [box, ragged, dilated]\n");
  EXPECT_NO_THROW(check(options().parse(bad), bad));
}

TEST(ShapeContextMethods, ModelsAndTrainingSetsOfTheThesis) {
  EXPECT_EQ(models().names(),
            (std::vector<std::string>{"SCOrigSVM", "SCSVM", "OrigSVM", "OrigLog"}));
  const Model& sc = models().at("SCSVM");
  EXPECT_TRUE(sc.shape_context && !sc.filter_bank && sc.svm);
  const Model& log = models().at("OrigLog");
  EXPECT_TRUE(!log.shape_context && log.filter_bank && !log.svm);
  EXPECT_EQ(training_sets().at("pencils_mugs").classes,
            (std::vector<std::string>{"pencil", "mug"}));
  EXPECT_THROW(models().at("SVM"), std::logic_error);
}

TEST(ShapeContextPlan, OneTrialPerTrainingSetInWorkerProcesses) {
  const Params p = resolve("training_sets: [mugs_cups, pencils]\n");
  const auto plan = make_plan(options().parse(p), p, {});
  ASSERT_EQ(plan->num_trials(), 2u);
  EXPECT_EQ(plan->trial_key(1), std::vector<Cell>{std::string("pencils")});
  EXPECT_EQ(plan->inner_key_columns(), std::vector<std::string>{"model"});
  EXPECT_FALSE(plan->thread_safe());  // libsvm's rand()
}

TEST(ShapeContextAggregate, ThesisLayoutsAndRobustnessRows) {
  harness::TrialTables tt;
  tt.trials = Table(std::vector<std::string>{"trial", "training_set", "model", "status", "error",
                                             "auc", "best_accuracy", "repeat_h", "robust_1",
                                             "robust_2", "robust_3"});
  tt.trials.add({{"trial", std::int64_t{0}},
                 {"training_set", std::string("pencils")},
                 {"model", std::string("SCSVM")},
                 {"status", std::string("ok")},
                 {"auc", 0.9},
                 {"best_accuracy", 0.8},
                 {"robust_1", 0.1},
                 {"robust_3", 0.3}});
  tt.trials.add({{"trial", std::int64_t{1}},
                 {"training_set", std::string("mugs_cups")},
                 {"model", std::string("OrigLog")},
                 {"status", std::string("ok")},
                 {"auc", 0.7},
                 {"best_accuracy", 0.6}});
  const harness::Aggregation agg = aggregate(Options(), tt);
  EXPECT_EQ(table_named(agg, "auc").to_csv(),
            "training_set,SCSVM,OrigLog\npencils,0.9,\nmugs_cups,,0.7\n");
  EXPECT_EQ(table_named(agg, "robustness").to_csv(),
            "training_set,model,level,deviation\npencils,SCSVM,dilated,0.1\n"
            "pencils,SCSVM,box,0.3\n");
  EXPECT_EQ(table_named(agg, "repeatability").size(), 0u);  // not measured
}

}  // namespace
}  // namespace tabletop::studies::shape_context
