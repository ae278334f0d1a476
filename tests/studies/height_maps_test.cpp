// The height-maps study through the `tabletop` command: the CI config runs, every method yields
// a row per scene with finite scores, and the results do not depend on --jobs.
#include <cmath>

#include <gtest/gtest.h>
#include <unistd.h>

#include "../cli_util.hpp"
#include "../data_root.hpp"
#include "tabletop/core/table.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

fs::path run_ci(int jobs) { return run_ci_config("height-maps", jobs); }

TEST(HeightMapsCi, EveryMethodScoresEveryScene) {
  const fs::path dir = run_ci(1);
  const Table t = Table::from_csv(slurp(dir / "trials.csv"), "trials.csv");
  ASSERT_EQ(t.size(), 2u * 2u * 9u);  // 2 scenes x without/with recognition x 9 methods
  for (std::size_t r = 0; r < t.size(); ++r) {
    EXPECT_EQ(t.text(r, "status"), "ok");
    EXPECT_EQ(t.text(r, "status"), "ok") << t.text(r, "method");
    const auto smse_all = t.number(r, "smse_pred_truth_all");
    ASSERT_TRUE(smse_all) << t.text(r, "method");
    EXPECT_GE(*smse_all, 0.0);
    // The trivial model predicts the observed mean everywhere: SMSE against the truth is ~1.
    if (t.text(r, "method") == "trivial") {
      EXPECT_NEAR(*smse_all, 1.0, 0.05);
    }
    // Interpolation reproduces the observations exactly on the observed cells.
    if (t.text(r, "method") == "nearest") {
      EXPECT_EQ(*t.number(r, "smse_pred_obs"), 0.0);
    }
    // Every GP method has a predictive variance, so an MSLL; the interpolators have none.
    const std::string m = t.text(r, "method");
    const bool gp = m != "nearest" && m != "natural" && m != "trivial";
    EXPECT_EQ(t.number(r, "msll_all").has_value(), gp) << m;
    // What each method conditions on: the subset GPs their subset (at most 150 free and 100
    // occupied cells), every other method every observed cell; the GPs' hyperparameter fit
    // (on the subset, n_subset) and its outcome are recorded.
    const double n_train = *t.number(r, "n_train"), n_observed = *t.number(r, "n_observed");
    if (m == "sod_confidence" || m == "sod_uniform") {
      EXPECT_EQ(n_train, *t.number(r, "n_subset")) << m;
      EXPECT_LE(n_train, 250.0) << m;
    } else {
      EXPECT_EQ(n_train, n_observed) << m;
    }
    EXPECT_EQ(t.number(r, "n_subset").has_value(), gp) << m;
    if (gp) {
      EXPECT_LT(*t.number(r, "n_subset"), n_observed) << m;
      const std::string fit = t.text(r, "fit_status");
      EXPECT_TRUE(fit == "CONVERGENCE" || fit == "NO_CONVERGENCE") << m << ": " << fit;
      EXPECT_GE(*t.number(r, "fit_iterations"), 1.0) << m;
    } else {
      EXPECT_EQ(t.text(r, "fit_status"), "") << m;
    }
  }
  EXPECT_TRUE(fs::exists(dir / "tables/summary.csv"));
  EXPECT_TRUE(fs::exists(dir / "example/example_map.csv"));
}

TEST(HeightMapsCi, IsByteIdenticalAtOneAndTwoJobs) {
  EXPECT_EQ(slurp(run_ci(1) / "trials.csv"), slurp(run_ci(2) / "trials.csv"));
  EXPECT_EQ(slurp(run_ci(1) / "tables/summary.csv"), slurp(run_ci(2) / "tables/summary.csv"));
}

fs::path data_root() { return tabletop::testing::test_data_root(); }

// Mode exploration on the CI config's scenes: 20 haptic measurements, re-predicted every 10.
fs::path run_exploration(int jobs) {
  const std::string j = std::to_string(jobs);
  const fs::path root =
      fs::path(::testing::TempDir()) / "tabletop_height_exploration" / std::to_string(::getpid());
  const fs::path out = root / ("jobs" + j), dir = out / "height-maps/exploration";
  if (!fs::exists(dir / "trials.csv")) {
    const CliResult r = run_tabletop(
        {"run", (fs::path(TABLETOP_SOURCE_DIR) / "experiments/height-maps/ci.yaml").string(),
         "--out", out.string(), "--name", "exploration", "--jobs", j, "-q", "--set",
         "mode=exploration", "--set", "exploration.budget=20", "--set", "exploration.every=10",
         "--set", "gp.methods=[sod_confidence, sr, nearest, natural, trivial]"},
        root / ("io" + j));
    EXPECT_EQ(r.status, 0) << r.err;
  }
  return dir;
}

TEST(HeightMapsExploration, ScoresEveryMethodEveryRoundAndTheCameraMapAsThePredictionMode) {
  const fs::path dir = run_exploration(1);
  const Table t = Table::from_csv(slurp(dir / "trials.csv"), "trials.csv");
  ASSERT_EQ(t.size(), 2u * 2u * 5u);  // scenes x recognition x methods
  const Table c = Table::from_csv(slurp(dir / "curves.csv"), "curves.csv");
  ASSERT_EQ(c.size(), t.size() * 3u);  // steps 0, 10, 20
  for (std::size_t r = 0; r < t.size(); ++r) {
    EXPECT_EQ(t.text(r, "status"), "ok") << t.text(r, "error");
    EXPECT_EQ(t.text(r, "status"), "ok") << t.text(r, "method");
    EXPECT_EQ(*t.number(r, "steps"), 20);
    EXPECT_EQ(*t.number(r, "path_length"), 20);  // one cell per measurement
    // Touch adds at most one known cell per measurement.
    EXPECT_GE(*t.number(r, "n_known_final"), *t.number(r, "n_seen"));
    EXPECT_LE(*t.number(r, "n_known_final"), *t.number(r, "n_seen") + 20);
  }
  // Step 0 is the camera's map: the interpolators (no random subset) score exactly what the
  // prediction mode scores on the same scenes.
  const Table pred = Table::from_csv(slurp(run_ci(1) / "trials.csv"), "trials.csv");
  int matched = 0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const std::string m = t.text(r, "method");
    if (m != "nearest" && m != "natural" && m != "trivial") continue;
    for (std::size_t q = 0; q < pred.size(); ++q)
      if (pred.text(q, "method") == m && pred.text(q, "scene") == t.text(r, "scene") &&
          pred.text(q, "recognition") == t.text(r, "recognition")) {
        EXPECT_DOUBLE_EQ(*t.number(r, "smse_all_camera"), *pred.number(q, "smse_pred_truth_all"))
            << m;
        ++matched;
      }
  }
  EXPECT_EQ(matched, 2 * 2 * 3);
  for (const char* f : {"tables/over_steps.csv", "tables/method_table.md", "tables/exploration.md"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
}

TEST(HeightMapsExploration, IsByteIdenticalAtOneAndTwoJobs) {
  EXPECT_EQ(slurp(run_exploration(1) / "trials.csv"), slurp(run_exploration(2) / "trials.csv"));
  EXPECT_EQ(slurp(run_exploration(1) / "curves.csv"), slurp(run_exploration(2) / "curves.csv"));
}

TEST(HeightMapsRecorded, ScoresHeldOutCellsOfTheStereoMugScene) {
  const fs::path mug = data_root() / "pcl/table_scene_mug_stereo_textured.pcd";
  if (!fs::exists(mug)) GTEST_SKIP() << "recorded data absent (" << mug << "); set TABLETOP_DATA";
  const fs::path root = fresh_dir("height_recorded_" + std::to_string(::getpid()));
  const CliResult r = run_tabletop(
      {"run", (fs::path(TABLETOP_SOURCE_DIR) / "experiments/height-maps/recorded.yaml").string(),
       "--out", (root / "out").string(), "--data-root", data_root().string(), "-q", "--set",
       "recorded.dir=pcl", "--set", "recorded.file=table_scene_mug_stereo_textured.pcd", "--set",
       "recorded.folds=2", "--set", "gp.methods=[sr, nearest, trivial]"},
      root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t =
      Table::from_csv(slurp(root / "out/height-maps/recorded/trials.csv"), "trials.csv");
  ASSERT_EQ(t.size(), 3u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t.text(k, "status"), "ok") << t.text(k, "method");
    EXPECT_GT(*t.number(k, "n_observed"), 1000.0);
    const double s = *t.number(k, "smse_heldout");
    // The trivial model's SMSE against held-out targets is ~1 by definition (0.1 for the
    // difference between fold and training means and variances).
    if (t.text(k, "method") == "trivial")
      EXPECT_NEAR(s, 1.0, 0.1);
    else
      EXPECT_LT(s, 1.0) << t.text(k, "method");
    // The virtual cameras' shadows hold out some of the observed cells, and are scored.
    const double n_shadow = *t.number(k, "n_shadow");
    EXPECT_GT(n_shadow, 0.0);
    EXPECT_LT(n_shadow, 3 * *t.number(k, "n_observed"));
    EXPECT_TRUE(std::isfinite(*t.number(k, "smse_shadow"))) << t.text(k, "method");
  }
}

// A 2000 x 2000 map (in grid.resolutions' documented range) needs at least 18 GiB per trial for
// the dense voxel block of its 800 voxels per column; three jobs need 54 GiB: refused before
// anything runs, naming the key; the quick scale's lower bound is in the log line.
TEST(HeightMapsMemory, AnImpossibleRunIsRefusedWithItsLowerBound) {
  const fs::path dir = fresh_dir("height_memory_" + std::to_string(::getpid()));
  const fs::path cfg = dir / "big.yaml";
  write_text(cfg, "study: height-maps\nscenes: 1\ngrid:\n  resolutions: [2000]\n");
  const CliResult r = run_tabletop(
      {"run", cfg.string(), "--out", (dir / "out").string(), "-q", "--jobs", "3"}, dir / "io");
  EXPECT_EQ(r.status, 2);
  const std::string head =
      "tabletop: error: " + cfg.string() +
      ":4: grid.resolutions: the estimated peak memory, 18.2 GiB per trial x 3 job(s) (at least: "
      "4000000 cells, 800 voxels per column; the compact GP's sparse factor comes on top), "
      "exceeds this machine's ";
  EXPECT_EQ(r.err.rfind(head, 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace

}  // namespace tabletop::testing
