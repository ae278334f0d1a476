// Study 7's code without the CLI: options, the training-set and model tables, the trial grid
// and the aggregation's layouts on hand-made trials.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "../data_root.hpp"

#include "aggregation_util.hpp"
#include "shape_context/aggregate.hpp"
#include "shape_context/images.hpp"
#include "shape_context/methods.hpp"
#include "shape_context/options.hpp"
#include "shape_context/plan.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/io/grasp_images.hpp"

namespace tabletop::studies::shape_context {
namespace {

using testing::table_named;

Params resolve(const std::string& yaml) {
  return resolve_params_text(options().params(), yaml, "test.yaml", {});
}

// The image, patch and feature keys sit in their groups (test_images, patch_px and window_radii
// had stood at the top level beside images.* and patches.*); only the run's lists are top-level.
TEST(ShapeContextOptions, OnlyTheListsOfTheRunAreTopLevelKeys) {
  std::vector<std::string> top;
  for (const auto& spec : options().params().specs())
    if (spec.key.find('.') == std::string::npos) top.push_back(spec.key);
  EXPECT_EQ(top, (std::vector<std::string>{"training_sets", "models"}));
  EXPECT_NE(options().params().find("images.test"), nullptr);
  EXPECT_NE(options().params().find("patches.size_px"), nullptr);
  EXPECT_NE(options().params().find("patches.window_radii"), nullptr);
}

TEST(ShapeContextOptions, ParseIntoTheTypedStruct) {
  const Options o =
      options().parse(resolve("models: [SCSVM, OrigLog]\npatches:\n  window_radii: [0, 2]\nsvm:\n  "
                              "folds: 3\nimages:\n  test: jacquard\n"));
  EXPECT_EQ(o.models, (std::vector<std::string>{"SCSVM", "OrigLog"}));
  EXPECT_EQ(o.shape_context.window_radii, (std::vector<int>{0, 2}));
  EXPECT_EQ(o.svm.folds, 3);
  EXPECT_EQ(o.svm.log2_c, (std::vector<double>{-3, -1, 1, 3, 5, 7}));  // the study's grid
  EXPECT_EQ(o.test_images, TestImages::kJacquard);
  EXPECT_THROW(resolve("images:\n  test: jacquard\n  test_per_class: 3\n"), ConfigError);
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
  EXPECT_FALSE(plan->thread_safe());  // libsvm seeds rand() per call (deliberate-seed)
}

TEST(ShapeContextAggregate, ThesisLayoutsAndRobustnessRows) {
  harness::TrialTables tt;
  tt.trials =
      Table(std::vector<std::string>{"trial", "training_set", "model", "status", "error", "auc",
                                     "best_accuracy", "majority_accuracy", "best_balanced_accuracy",
                                     "repeat_h", "robust_1", "robust_2", "robust_3"});
  tt.trials.add({{"trial", std::int64_t{0}},
                 {"training_set", std::string("pencils")},
                 {"model", std::string("SCSVM")},
                 {"status", std::string("ok")},
                 {"auc", 0.9},
                 {"best_accuracy", 0.8},
                 {"majority_accuracy", 0.7},
                 {"best_balanced_accuracy", 0.75},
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
  EXPECT_EQ(table_named(agg, "balanced_accuracy").to_csv(),
            "training_set,balanced_SCSVM,majority_SCSVM,balanced_OrigLog,majority_OrigLog\n"
            "pencils,0.75,0.7,,\nmugs_cups,,,,\n");
  EXPECT_EQ(table_named(agg, "robustness").to_csv(),
            "training_set,model,level,deviation\npencils,SCSVM,dilated,0.1\n"
            "pencils,SCSVM,box,0.3\n");
  // Not measured: no table (a switched-off part is absent from the report).
  for (const auto& t : agg.tables) EXPECT_NE(t.name, "repeatability");
}

}  // namespace
}  // namespace tabletop::studies::shape_context

namespace tabletop::studies::shape_context {
namespace {

// Jacquard labels by hand: the grasp point is a rectangle's centre pixel; the rectangle mode
// paints the rectangle on the object.
TEST(ShapeContextJacquard, GraspPointsAndRectanglesAsLabelled) {
  io::LabelledImage li;
  li.image = RgbImage{40, 40, std::vector<std::uint8_t>(40 * 40 * 3, 128)};
  li.mask = Mask(40, 40, 0);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 30; ++x) li.mask.at(x, y) = 1;  // object: x < 30
  io::GraspRectangle g;
  g.centre = {25.2, 20.4};
  g.angle_rad = 0;  // opening along x
  g.opening_px = 20;
  g.jaw_px = 10;
  li.grasps = {g};
  const synth::Rendering points = jacquard_rendering(li, JacquardLabel::kCentres);
  int n = 0;
  for (std::uint8_t v : points.grasp.data) n += v;
  EXPECT_EQ(n, 1);
  EXPECT_EQ(points.grasp.at(25, 20), 1);
  // |x - 25.2| <= 10 and |y - 20.4| <= 5 on the object (x < 30): x 16..29, y 16..25.
  const synth::Rendering rect = jacquard_rendering(li, JacquardLabel::kRectangles);
  n = 0;
  for (std::uint8_t v : rect.grasp.data) n += v;
  EXPECT_EQ(n, 14 * 10);
}

// Leave one object out: one trial per Jacquard object, keyed by its id.
TEST(ShapeContextJacquard, LeaveOneObjectOutHasATrialPerObject) {
  const std::filesystem::path root = tabletop::testing::test_data_root();
  if (!std::filesystem::exists(root / "grasp_images/jacquard"))
    GTEST_SKIP() << "recorded data absent (" << root << "); set TABLETOP_DATA";
  const Params p =
      resolve("images:\n  test: jacquard\njacquard:\n  protocol: leave_one_object_out\n");
  harness::RunEnv env;
  env.data_root = root;
  const auto plan = make_plan(options().parse(p), p, env);
  ASSERT_EQ(plan->num_trials(), 6u);
  EXPECT_EQ(plan->trial_key(0), std::vector<Cell>{std::string("1a9fa4c269cfcc1b738e43095496b061")});
}

// A real view's positive share, computed by hand (Python over its mask and grasp file, the
// patch rule: 10 px patches, scored when >= 10% object or holding a grasp point): 39 of 493.
TEST(ShapeContextJacquard, ARealViewsPositiveShareMatchesTheHandCount) {
  const std::filesystem::path dir = tabletop::testing::test_data_root() / "grasp_images/jacquard";
  if (!std::filesystem::exists(dir))
    GTEST_SKIP() << "recorded data absent (" << dir << "); set TABLETOP_DATA";
  const auto views = io::load_jacquard(dir);
  const auto it = std::find_if(views.begin(), views.end(), [](const io::LabelledImage& v) {
    return v.name == "0_1a9fa4c269cfcc1b738e43095496b061";
  });
  ASSERT_NE(it, views.end());
  Rng rng(1);
  const ImageFeatures f =
      features_of(jacquard_rendering(*it, JacquardLabel::kCentres), Options{}, rng, true);
  int pos = 0, neg = 0;
  for (int l : f.label) pos += l == 1, neg += l == 0;
  EXPECT_EQ(pos, 39);
  EXPECT_EQ(neg, 454);
}

}  // namespace
}  // namespace tabletop::studies::shape_context
