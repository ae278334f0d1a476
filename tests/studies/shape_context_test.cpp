// The shape-context study through the `tabletop` command: the CI config runs, every training
// set has a row per model with a valid ROC, and the results do not depend on --jobs.
#include <gtest/gtest.h>
#include <unistd.h>

#include "../cli_util.hpp"
#include "../data_root.hpp"
#include "tabletop/core/table.hpp"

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
  // A missing folder is a one-line error before anything runs.
  const CliResult bad = run_tabletop(
      {"run", (fs::path(TABLETOP_SOURCE_DIR) / "experiments/shape-context/jacquard.yaml").string(),
       "--out", (root / "out2").string(), "-q", "--set", "jacquard.dir=/nonexistent/jacquard"},
      root / "io2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "tabletop: error: /nonexistent/jacquard: not a directory\n");
  EXPECT_FALSE(fs::exists(root / "out2"));
}

}  // namespace
}  // namespace tabletop::testing
