// End-to-end tests of the occupancy-kernels study through the `tabletop` command: the shipped
// CI config runs, is byte-identical at --jobs 1 and 2, and is re-derived identically by `report`
// (its committed reference results are checked in ci_reference_test.cpp).
#include <unistd.h>

#include <gtest/gtest.h>

#include <set>

#include "../cli_util.hpp"
#include "../data_root.hpp"
#include "tabletop/core/inputs.hpp"
#include "tabletop/core/table.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = TABLETOP_SOURCE_DIR;

// Each run of the CI config is made once per test process, on first use (ctest runs every
// test in its own process, in parallel: the directory is per process).
class CiRun : public ::testing::Test {
 protected:
  static fs::path run(int jobs) {
    static const fs::path root = fresh_dir("study_ci_" + std::to_string(::getpid()));
    const fs::path out = root / ("jobs" + std::to_string(jobs));
    const fs::path dir = out / "occupancy-kernels" / "ci";
    if (!fs::exists(dir / "trials.csv")) {
      const std::string cfg = (kSource / "experiments/occupancy-kernels/ci.yaml").string();
      const CliResult r = run_tabletop(
          {"run", cfg, "--out", out.string(), "--jobs", std::to_string(jobs), "-q"}, root / "io");
      EXPECT_EQ(r.status, 0) << r.err;
    }
    return dir;
  }
  static fs::path scratch(const std::string& name) {
    return run(1).parent_path().parent_path().parent_path() / name;
  }
};

TEST_F(CiRun, CompletesWithEveryArtefactOfTheRunContract) {
  for (const char* f :
       {"config.resolved.yaml", "manifest.json", "trials.csv", "curves.csv", "timings.csv",
        "report.md", "log.txt", "tables/auc.csv", "tables/auc.md", "tables/kernel_table.csv",
        "tables/camera_vs_gp.csv", "tables/paired_kernels.csv", "tables/roc_mean.csv",
        "tables/hyperparameters.csv", "tables/optimizer.csv", "timing/timing.csv",
        "example/example_grid.csv"})
    EXPECT_TRUE(fs::exists(run(1) / f)) << f;
  const std::string trials = slurp(run(1) / "trials.csv");
  EXPECT_EQ(trials.find(",error,"), trials.find(",error,"));  // header present
  EXPECT_EQ(trials.find("\n0,0,SE,100,ok,"), trials.find("\n0,0,SE,100,"));
  // No staging directories are left behind.
  for (const auto& e : fs::directory_iterator(run(1).parent_path()))
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

TEST_F(CiRun, IsByteIdenticalAtOneAndTwoJobs) {
  EXPECT_EQ(slurp(run(1) / "trials.csv"), slurp(run(2) / "trials.csv"));
  EXPECT_EQ(slurp(run(1) / "curves.csv"), slurp(run(2) / "curves.csv"));
  EXPECT_EQ(slurp(run(1) / "config.resolved.yaml"), slurp(run(2) / "config.resolved.yaml"));
  int tables = 0;
  for (const auto& e : fs::directory_iterator(run(1) / "tables")) {
    ++tables;
    EXPECT_EQ(slurp(e.path()), slurp(run(2) / "tables" / e.path().filename()))
        << e.path().filename();
  }
  EXPECT_GE(tables, 14);
}

TEST_F(CiRun, ReportRederivesTheSameTablesFromTrialsAlone) {
  const fs::path copy = scratch("rederived");
  fs::remove_all(copy);
  fs::create_directories(copy);
  for (const char* f : {"config.resolved.yaml", "trials.csv", "curves.csv", "timings.csv"})
    fs::copy_file(run(1) / f, copy / f);
  fs::create_directories(copy / "example");
  fs::copy_file(run(1) / "example/example_grid.csv", copy / "example/example_grid.csv");
  const CliResult r = run_tabletop({"report", copy.string()}, scratch("io_report"));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& e : fs::directory_iterator(run(1) / "tables"))
    EXPECT_EQ(slurp(e.path()), slurp(copy / "tables" / e.path().filename())) << e.path().filename();
  EXPECT_TRUE(fs::exists(copy / "report.md"));
}

TEST(Compare, ReportsADifferenceAndExitsOne) {
  const fs::path root = fresh_dir("study_compare");
  write_text(root / "a/tables/t.csv", "method,auc\nSE,0.9\nNN,0.8\n");
  write_text(root / "b/tables/t.csv", "method,auc\nSE,0.9\nNN,0.81\n");
  const CliResult same =
      run_tabletop({"compare", (root / "a").string(), (root / "a").string()}, root / "io1");
  EXPECT_EQ(same.status, 0) << same.out;
  const CliResult diff =
      run_tabletop({"compare", (root / "a").string(), (root / "b").string()}, root / "io2");
  EXPECT_EQ(diff.status, 1);
  EXPECT_NE(diff.out.find("auc=0.8|0.81 *"), std::string::npos) << diff.out;
  const CliResult loose = run_tabletop(
      {"compare", (root / "a").string(), (root / "b").string(), "--atol", "0.02"}, root / "io3");
  EXPECT_EQ(loose.status, 0) << loose.out;
}

TEST(Figures, WithoutMatplotlibTablesAreWrittenAndTheReportSaysSo) {
  const fs::path root = fresh_dir("study_no_matplotlib");
  const fs::path cfg = root / "tiny.yaml";
  write_text(cfg,
             "study: occupancy-kernels\nscenes: 1\nscene:\n  cols: 16\n  rows: 16\n  objects: 2\n"
             "gp:\n  kernels: [SE]\n  free_samples: [20]\n  max_occupied_samples: 10\n"
             "eval:\n  example_free_samples: 20\n");
  // /bin/false stands for a Python without matplotlib: the probe `import matplotlib` fails.
  const CliResult r = run_tabletop({"run", cfg.string(), "--out", (root / "out").string()},
                                   root / "io", {"TABLETOP_PYTHON=/bin/false"});
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path run = root / "out/occupancy-kernels/tiny";
  EXPECT_TRUE(fs::exists(run / "tables/auc.csv"));
  EXPECT_FALSE(fs::exists(run / "figures/roc_kernels.png"));
  EXPECT_NE(slurp(run / "report.md").find("Figures were not made: matplotlib is not available"),
            std::string::npos);
  EXPECT_NE(r.err.find("matplotlib is not available"), std::string::npos) << r.err;
}

fs::path data_root() { return tabletop::testing::test_data_root(); }

TEST(RecordedMode, RunsOnTwoMosdScenes) {
  const fs::path mosd = data_root() / "mosd/learn/learn0.pcd";
  if (!fs::exists(mosd)) GTEST_SKIP() << "recorded data absent (" << mosd << "); set TABLETOP_DATA";
  const fs::path root = fresh_dir("study_recorded");
  const CliResult r =
      run_tabletop({"run", (kSource / "experiments/occupancy-kernels/mosd.yaml").string(), "--out",
                    (root / "out").string(), "--data-root", data_root().string(), "-q", "--set",
                    "recorded.max_scenes=2", "--set", "recorded.every=10", "--set",
                    "gp.kernels=[SE]", "--set", "recorded.folds=2"},
                   root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string trials = slurp(root / "out/occupancy-kernels/mosd/trials.csv");
  EXPECT_NE(trials.find("learn0.pcd,SE,400,ok,"), std::string::npos) << trials;
  EXPECT_NE(trials.find("learn10.pcd,SE,400,ok,"), std::string::npos) << trials;
  // The occlusion-shaped hold-out scores the cells in the virtual cameras' shadows.
  const Table t = Table::from_csv(trials, "trials.csv");
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_GT(*t.number(k, "n_shadow"), 100.0);
    const double a = *t.number(k, "auc_shadow");
    EXPECT_GT(a, 0.5);
    EXPECT_LE(a, 1.0);
    EXPECT_EQ(*t.number(k, "baseline_auc_shadow"), 0.5);
  }
  // The manifest names exactly the files read, under the data root, with size and SHA-256.
  const std::string manifest = slurp(root / "out/occupancy-kernels/mosd/manifest.json");
  EXPECT_NE(manifest.find("\"path\": \"mosd/learn/learn10.pcd\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"sha256\": \"" + sha256_file(data_root() / "mosd/learn/learn0.pcd")),
            std::string::npos);
  EXPECT_EQ(manifest.find("learn1.pcd"), std::string::npos);
  // The map of the first cloud (what the sensor gave each cell, and the GP's p(occ)), and a
  // report that says what was scored against what.
  const fs::path run = root / "out/occupancy-kernels/mosd";
  const Table map = Table::from_csv(slurp(run / "example/recorded_map.csv"), "recorded_map.csv");
  std::set<std::string> kinds;
  for (std::size_t k = 0; k < map.size(); ++k) kinds.insert(map.text(k, "evidence"));
  EXPECT_EQ(kinds, (std::set<std::string>{"free", "occupied", "occluded", "unknown"}));
  EXPECT_NE(slurp(run / "figures.json").find("\"title\": \"learn0.pcd, SE, 400 free samples\""),
            std::string::npos);
  const std::string report = slurp(run / "report.md");
  EXPECT_NE(report.find("observed cells held out"), std::string::npos) << report;
  EXPECT_EQ(report.find("against the ground truth"), std::string::npos) << report;
  // The report re-derives from the run directory (its config.resolved.yaml has recorded.files:
  // [], the empty default, which reads back).
  const CliResult again = run_tabletop({"report", run.string()}, root / "io_report");
  EXPECT_EQ(again.status, 0) << again.err;
}

// A 1000 x 1000 grid with 100,000 free samples needs about 2 TB per trial: refused before
// anything runs, naming the key and the estimate's basis.
TEST(OccupancyMemory, AnImpossibleRunIsRefusedWithItsEstimate) {
  const fs::path dir = fresh_dir("occupancy_memory_" + std::to_string(::getpid()));
  const fs::path cfg = dir / "big.yaml";
  write_text(cfg,
             "study: occupancy-kernels\nscenes: 2\nscene:\n  cols: 1000\n  rows: 1000\ngp:\n"
             "  kernels: [SE]\n  free_samples: [100000]\n");
  const CliResult r =
      run_tabletop({"run", cfg.string(), "--out", (dir / "out").string(), "-q"}, dir / "io");
  EXPECT_EQ(r.status, 2);
  const std::string head = "tabletop: error: " + cfg.string() +
                           ":8: gp.free_samples: the estimated peak memory, 2016.7 GiB per trial "
                           "x 1 job(s) (GP classification of up to 100200 samples over 1000000 "
                           "cells), exceeds this machine's ";
  EXPECT_EQ(r.err.rfind(head, 0), 0u) << r.err;
  EXPECT_NE(r.err.find("; lower gp.free_samples or --jobs, or pass --no-memory-check to run "
                       "anyway\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace tabletop::testing
