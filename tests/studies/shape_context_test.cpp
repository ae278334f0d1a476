// The shape-context study through the `tabletop` command: the CI config runs, every training
// set has a row per model with a valid ROC, and the results do not depend on --jobs.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <nlohmann/json.hpp>

#include "../cli_util.hpp"
#include "../data_root.hpp"
#include "tabletop/core/table.hpp"
#include "tabletop/grasp/backdrop.hpp"
#include "tabletop/io/grasp_images.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

fs::path run_ci(int jobs) { return run_ci_config("shape-context", jobs); }

TEST(ShapeContextCi, EveryTrainingSetScoresEveryModel) {
  const fs::path dir = run_ci(1);
  const Table t = Table::from_csv(slurp(dir / "trials.csv"), "trials.csv");
  ASSERT_EQ(t.size(), 4u * 4u);
  for (std::size_t r = 0; r < t.size(); ++r) {
    EXPECT_EQ(t.text(r, "status"), "ok");
    const double auc = *t.number(r, "auc"), acc = *t.number(r, "best_accuracy");
    EXPECT_GE(auc, 0.0);
    EXPECT_LE(auc, 1.0);
    // The best threshold is at least as good as calling every patch negative.
    const double n = *t.number(r, "test_patches"), pos = *t.number(r, "test_positives");
    EXPECT_GE(acc + 1e-12, (n - pos) / n);
    EXPECT_GT(pos, 0.0);
    const std::string m = t.text(r, "model");
    EXPECT_EQ(*t.number(r, "dim"), m == "SCSVM" ? 180.0 : m == "SCOrigSVM" ? 282.0 : 102.0);
    EXPECT_EQ(t.number(r, "svm_c").has_value(), m != "OrigLog");
    // Whether libsvm's Platt sigmoid came out inverted: recorded for every SVM, 0 or 1.
    const auto inverted = t.number(r, "svm_platt_inverted");
    EXPECT_EQ(inverted.has_value(), m != "OrigLog");
    if (inverted) {
      EXPECT_TRUE(*inverted == 0 || *inverted == 1) << *inverted;
    }
    // Repeatability: 2 images x 8 classes, at most 10 points each, each term in [0, 1].
    const double h = *t.number(r, "repeat_h"), points = *t.number(r, "repeat_points");
    EXPECT_GT(points, 0.0);
    EXPECT_LE(points, 160.0);
    EXPECT_GE(h, 0.0);
    EXPECT_LE(h, points);
    EXPECT_NEAR(h, *t.number(r, "repeat_h_trained") + *t.number(r, "repeat_h_untrained"), 1e-9);
    // Robustness: a deviation per degraded mask, a fraction of the image diagonal.
    for (const char* c : {"robust_1", "robust_2", "robust_3"}) {
      const auto d = t.number(r, c);
      ASSERT_TRUE(d.has_value()) << c;
      EXPECT_GE(*d, 0.0);
      EXPECT_LE(*d, 1.0);
    }
  }
  const Table curves = Table::from_csv(slurp(dir / "curves.csv"), "curves.csv");
  EXPECT_GT(curves.size(), 16u * 3);
  EXPECT_TRUE(fs::exists(dir / "tables/best_accuracy.csv"));
  EXPECT_TRUE(fs::exists(dir / "tables/robustness.csv"));
  EXPECT_TRUE(fs::exists(dir / "figures/roc_mugs_cups.png"));
  EXPECT_TRUE(fs::exists(dir / "figures/maps_mugs_cups.png"));
  EXPECT_TRUE(fs::exists(dir / "example/maps_pencils.json"));
  EXPECT_TRUE(fs::exists(dir / "example/images/mug_0.ppm"));
}

TEST(ShapeContextCi, IsByteIdenticalAtOneAndTwoJobs) {
  EXPECT_EQ(slurp(run_ci(1) / "trials.csv"), slurp(run_ci(2) / "trials.csv"));
  EXPECT_EQ(slurp(run_ci(1) / "curves.csv"), slurp(run_ci(2) / "curves.csv"));
}

// A training set's sample and SVM folds are keyed by its name, not by its place in the config:
// run alone, mugs_cups (the second of CI's four sets) scores as it does beside the others.
TEST(ShapeContextCi, ATrainingSetScoresTheSameAloneAsBesideOthers) {
  const Table all = Table::from_csv(slurp(run_ci(2) / "trials.csv"), "trials.csv");
  const fs::path root = fresh_dir("shape_context_alone_" + std::to_string(::getpid()));
  const CliResult r = run_tabletop(
      {"run", (fs::path(TABLETOP_SOURCE_DIR) / "experiments/shape-context/ci.yaml").string(),
       "--out", (root / "out").string(), "-q", "--set", "training_sets=[mugs_cups]"},
      root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table alone = Table::from_csv(slurp(root / "out/shape-context/ci/trials.csv"), "alone");
  ASSERT_EQ(alone.size(), 4u);
  std::size_t matched = 0;
  for (std::size_t a = 0; a < alone.size(); ++a)
    for (std::size_t b = 0; b < all.size(); ++b) {
      if (all.text(b, "training_set") != "mugs_cups" ||
          all.text(b, "model") != alone.text(a, "model"))
        continue;
      ++matched;
      for (const char* c : {"auc", "best_accuracy", "train_patches", "svm_c", "svm_gamma",
                            "svm_cv_accuracy", "repeat_h"})
        EXPECT_EQ(alone.number(a, c), all.number(b, c)) << alone.text(a, "model") << " " << c;
    }
  EXPECT_EQ(matched, 4u);
}

fs::path data_root() { return tabletop::testing::test_data_root(); }

TEST(ShapeContextJacquard, ModelsTrainedOnSyntheticImagesScoreTheJacquardViews) {
  const fs::path dir = data_root() / "grasp_images/jacquard";
  if (!fs::exists(dir)) GTEST_SKIP() << "recorded data absent (" << dir << "); set TABLETOP_DATA";
  const fs::path root = fresh_dir("sc_jacquard_" + std::to_string(::getpid()));
  const CliResult r = run_tabletop(
      {"run", (fs::path(TABLETOP_SOURCE_DIR) / "experiments/shape-context/jacquard.yaml").string(),
       "--out", (root / "out").string(), "--data-root", data_root().string(), "-q", "--set",
       "training_sets=[mugs_cups]", "--set", "images.train_per_class=3", "--set", "svm.log2_c=[1]",
       "--set", "svm.log2_gamma=[-7]", "--set", "repeat.images_per_class=0"},
      root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t =
      Table::from_csv(slurp(root / "out/shape-context/jacquard/trials.csv"), "trials.csv");
  ASSERT_EQ(t.size(), 4u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_GT(*t.number(k, "test_patches"), 1000.0);  // every object patch of ~30 views
    EXPECT_GT(*t.number(k, "test_positives"), 0.0);
    EXPECT_GE(*t.number(k, "auc"), 0.0);
  }
  // The probability maps on the first view of each of the 6 objects, with their grasp points.
  const fs::path run = root / "out/shape-context/jacquard";
  EXPECT_TRUE(fs::exists(run / "figures/view_maps_mugs_cups.png"));
  const auto maps = nlohmann::json::parse(slurp(run / "example/view_maps_mugs_cups.json"));
  ASSERT_EQ(maps["images"].size(), 6u);
  for (const auto& [name, entry] : maps["images"].items()) {
    EXPECT_EQ(name.rfind("0_", 0), 0u) << name;  // each object's first view
    EXPECT_GT(entry["truth"].size(), 10u) << name;
    EXPECT_EQ(entry["models"].size(), 4u) << name;
    EXPECT_TRUE(fs::exists(run / entry["image"].get<std::string>())) << name;
  }
  // A missing folder is a one-line error before anything runs.
  const CliResult bad = run_tabletop(
      {"run", (fs::path(TABLETOP_SOURCE_DIR) / "experiments/shape-context/jacquard.yaml").string(),
       "--out", (root / "out2").string(), "-q", "--set", "jacquard.dir=/nonexistent/jacquard"},
      root / "io2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "tabletop: error: /nonexistent/jacquard: not a directory\n");
  EXPECT_FALSE(fs::exists(root / "out2"));
}

// Cornell's photograph (a remote control on a white board): the backdrop rule finds the remote,
// every labelled grasp centre lies on it, and the study tests the models on its patches.
TEST(ShapeContextCornell, TheBackdropMaskHoldsTheGraspsAndTheStudyScoresThem) {
  const fs::path src = data_root() / "grasp_images/cornell";
  if (!fs::exists(src)) GTEST_SKIP() << "recorded data absent (" << src << "); set TABLETOP_DATA";
  const auto views = io::load_cornell_dir(src);
  ASSERT_EQ(views.size(), 1u);
  const Mask m = grasp::object_on_backdrop(views[0].image);
  std::size_t area = 0;
  for (auto v : m.data) area += v;
  // The remote: about 40 x 105 px of the 640 x 480 image (by eye), not the board or the floor.
  EXPECT_GT(area, 2000u);
  EXPECT_LT(area, 8000u);
  ASSERT_EQ(views[0].grasps.size(), 4u);
  for (const auto& g : views[0].grasps)
    EXPECT_TRUE(m.at(static_cast<int>(std::lround(g.centre.x())),
                     static_cast<int>(std::lround(g.centre.y()))))
        << g.centre.transpose();
  const fs::path root = fresh_dir("sc_cornell_" + std::to_string(::getpid()));
  const CliResult r = run_tabletop(
      {"run", (fs::path(TABLETOP_SOURCE_DIR) / "experiments/shape-context/cornell.yaml").string(),
       "--out", (root / "out").string(), "--data-root", data_root().string(), "-q", "--set",
       "training_sets=[mugs_cups]", "--set", "images.train_per_class=3", "--set", "svm.log2_c=[1]",
       "--set", "svm.log2_gamma=[-7]", "--set", "repeat.images_per_class=0"},
      root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path run = root / "out/shape-context/cornell";
  const Table t = Table::from_csv(slurp(run / "trials.csv"), "trials.csv");
  ASSERT_EQ(t.size(), 4u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t.text(k, "status"), "ok");
    EXPECT_EQ(*t.number(k, "test_positives"), 4.0);  // one patch per grasp centre here
    EXPECT_GT(*t.number(k, "test_patches"), 20.0);
  }
  EXPECT_TRUE(fs::exists(run / "figures/view_maps_mugs_cups.png"));
}

// Leave one object out on two objects (a folder of links to their views): one trial per
// object, each with the probability maps of its own first view and no synthetic maps (an
// earlier version named figures of synthetic maps it never wrote).
TEST(ShapeContextJacquard, LeaveOneObjectOutMapsTheHeldOutViews) {
  const fs::path src = data_root() / "grasp_images/jacquard";
  if (!fs::exists(src)) GTEST_SKIP() << "recorded data absent (" << src << "); set TABLETOP_DATA";
  const fs::path root = fresh_dir("sc_loo_" + std::to_string(::getpid()));
  const std::vector<std::string> objects{"1a9fa4c269cfcc1b738e43095496b061",
                                         "2206259551e94d263321831d2245cf06"};
  for (const auto& o : objects) fs::create_directory_symlink(src / o, root / o);
  const CliResult r = run_tabletop(
      {"run",
       (fs::path(TABLETOP_SOURCE_DIR) / "experiments/shape-context/jacquard-loo.yaml").string(),
       "--out", (root / "out").string(), "-q", "--set", "jacquard.dir=" + root.string(), "--set",
       "svm.log2_c=[1]", "--set", "svm.log2_gamma=[-7]", "--set", "models=[OrigLog, SCSVM]"},
      root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("plot.py failed"), std::string::npos) << r.err;
  const fs::path run = root / "out/shape-context/jacquard-loo";
  const Table t = Table::from_csv(slurp(run / "trials.csv"), "trials.csv");
  ASSERT_EQ(t.size(), 2u * 2u);
  for (const auto& o : objects) {
    EXPECT_TRUE(fs::exists(run / ("figures/view_maps_" + o + ".png"))) << o;
    EXPECT_FALSE(fs::exists(run / ("figures/maps_" + o + ".png"))) << o;
    const auto maps = nlohmann::json::parse(slurp(run / ("example/view_maps_" + o + ".json")));
    ASSERT_EQ(maps["images"].size(), 1u);
    EXPECT_TRUE(maps["images"].contains("0_" + o));
  }
}

}  // namespace
}  // namespace tabletop::testing
