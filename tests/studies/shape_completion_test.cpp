// The shape-completion study through the `tabletop` command: the CI config runs, every view
// yields a row per method with consistent MeshDev statistics, results do not depend on --jobs
// (the trials run in worker processes), meshes are written on request, and the YCB scans load.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <set>

#include "../cli_util.hpp"
#include "../data_root.hpp"
#include "tabletop/core/table.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kCi = fs::path(TABLETOP_SOURCE_DIR) / "experiments/shape-completion/ci.yaml";

fs::path run_ci(int jobs) { return run_ci_config("shape-completion", jobs); }

TEST(ShapeCompletionCi, EveryViewHasEveryMethodWithOrderedStatistics) {
  const fs::path dir = run_ci(1);
  const Table t = Table::from_csv(slurp(dir / "trials.csv"), "trials.csv");
  // 3 objects x 2 orientations x (cloud, delaunay, 2 searches x poisson5 with/without).
  ASSERT_EQ(t.size(), 3u * 2u * 6u);
  for (std::size_t r = 0; r < t.size(); ++r) {
    const std::string m = t.text(r, "method");
    EXPECT_EQ(t.text(r, "status"), "ok");
    EXPECT_EQ(t.text(r, "mesh_status"), "ok") << m;
    const auto cen = t.number(r, "centroid_error_pct");
    ASSERT_TRUE(cen) << m;
    EXPECT_GE(*cen, 0.0);
    if (m == "cloud") continue;
    const double lo = *t.number(r, "dev_min_m"), q1 = *t.number(r, "dev_q1_m"),
                 med = *t.number(r, "dev_median_m"), q3 = *t.number(r, "dev_q3_m"),
                 hi = *t.number(r, "dev_max_m");
    EXPECT_LE(0.0, lo);
    EXPECT_LE(lo, q1);
    EXPECT_LE(q1, med);
    EXPECT_LE(med, q3);
    EXPECT_LE(q3, hi);
    // A mesh of the object within a few centimetres of it (a 13 cm box, a can, a mug).
    EXPECT_LT(med, 0.03) << t.text(r, "object") << " " << m;
    EXPECT_NEAR(*t.number(r, "dev_median_norm"), med / *t.number(r, "bbox_diagonal_m"), 1e-12);
    if (m != "delaunay") {
      EXPECT_GT(*t.number(r, "mirrored"), 100.0);
      const double alpha = *t.number(r, "alpha_deg");
      EXPECT_LE(std::abs(alpha), 20.0 + 1e-9);
      if (t.text(r, "search") == "shift") {
        EXPECT_EQ(alpha, 0.0);
      }
    }
  }
  for (const char* f : {"tables/summary.csv", "tables/plausibility_fit.csv", "example/points.csv",
                        "example/meshes.json", "figures/deviation_shift_orientation.png",
                        "figures/example.png", "figures/plausibility.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
}

TEST(ShapeCompletionCi, IsByteIdenticalAtOneAndTwoJobs) {
  EXPECT_EQ(slurp(run_ci(1) / "trials.csv"), slurp(run_ci(2) / "trials.csv"));
  EXPECT_EQ(slurp(run_ci(1) / "tables/summary.csv"), slurp(run_ci(2) / "tables/summary.csv"));
}

TEST(ShapeCompletion, WritesEachMeshAsPlyOnRequest) {
  const fs::path root = fresh_dir("shape_ply_" + std::to_string(::getpid()));
  const CliResult r = run_tabletop(
      {"run", kCi.string(), "--out", (root / "out").string(), "-q", "--set", "objects=[can]",
       "--set", "orientations_deg=[45]", "--set", "output.write_meshes=true"},
      root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path meshes = root / "out/shape-completion/ci/meshes/can";
  for (const char* f : {"45_none_delaunay.ply", "45_shift_poisson5.ply",
                        "45_shift_orientation_poisson5_plaus.ply"}) {
    ASSERT_TRUE(fs::exists(meshes / f)) << f;
    EXPECT_EQ(slurp(meshes / f).rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  }
}

// Deviations and centroid errors are normalised by the object's size: the diagonal of its own
// box (13 x 7.5 x 7 cm for the tea box), the same at 45 degrees as at 0 (the table-aligned box
// of the turned box would be 31% larger).
TEST(ShapeCompletion, NormalisesByTheObjectsOwnBoxAtEveryOrientation) {
  const fs::path root = fresh_dir("shape_diagonal_" + std::to_string(::getpid()));
  const CliResult r = run_tabletop(
      {"run", kCi.string(), "--out", (root / "out").string(), "-q", "--set", "objects=[box_tea]",
       "--set", "orientations_deg=[0, 45]", "--set", "eval.samples=500"},
      root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = Table::from_csv(slurp(root / "out/shape-completion/ci/trials.csv"), "trials.csv");
  std::set<double> orientations;
  for (std::size_t k = 0; k < t.size(); ++k) {
    orientations.insert(*t.number(k, "orientation_deg"));
    EXPECT_NEAR(*t.number(k, "bbox_diagonal_m"),
                std::sqrt(0.13 * 0.13 + 0.075 * 0.075 + 0.07 * 0.07), 1e-12)
        << t.text(k, "method") << " at " << *t.number(k, "orientation_deg");
  }
  EXPECT_EQ(orientations, (std::set<double>{0, 45}));
}

fs::path data_root() { return tabletop::testing::test_data_root(); }

TEST(ShapeCompletionYcb, CompletesAScannedMustardBottle) {
  const fs::path mesh = data_root() / "ycb_meshes/YcbMustardBottle/mesh.obj";
  if (!fs::exists(mesh)) GTEST_SKIP() << "recorded data absent (" << mesh << "); set TABLETOP_DATA";
  const fs::path root = fresh_dir("shape_ycb_" + std::to_string(::getpid()));
  const CliResult r = run_tabletop(
      {"run", kCi.string(), "--out", (root / "out").string(), "--data-root", data_root().string(),
       "-q", "--set", "objects=[YcbMustardBottle]", "--set", "orientations_deg=[0]"},
      root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = Table::from_csv(slurp(root / "out/shape-completion/ci/trials.csv"), "trials.csv");
  ASSERT_EQ(t.size(), 6u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t.text(k, "mesh_status"), "ok") << t.text(k, "method");
    // The bottle is about 19 cm tall: its bounding-box diagonal is some 20-25 cm.
    EXPECT_GT(*t.number(k, "bbox_diagonal_m"), 0.15);
    EXPECT_LT(*t.number(k, "bbox_diagonal_m"), 0.3);
  }
}

TEST(ShapeCompletionRecorded, ScoresTheYcbVideoViewsAgainstThePosedModelPoints) {
  const fs::path frames = data_root() / "ycb_video/frames";
  if (!fs::exists(frames))
    GTEST_SKIP() << "recorded data absent (" << frames << "); set TABLETOP_DATA";
  const fs::path root = fresh_dir("shape_rec_" + std::to_string(::getpid()));
  const fs::path config =
      fs::path(TABLETOP_SOURCE_DIR) / "experiments/shape-completion/recorded.yaml";
  const CliResult r =
      run_tabletop({"run", config.string(), "--out", (root / "out").string(), "--data-root",
                    data_root().string(), "-q", "--set", "recorded.max_views=2", "--set",
                    "symmetry.searches=[shift_footprint]", "--set", "mesh.poisson_depths=[5]"},
                   root / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path dir = root / "out/shape-completion/recorded";
  const Table t = Table::from_csv(slurp(dir / "trials.csv"), "trials.csv");
  // The first two labelled objects of frame 000001 x (cloud, delaunay, poisson5 with/without).
  ASSERT_EQ(t.size(), 2u * 4u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    ASSERT_EQ(t.text(k, "status"), "ok") << t.text(k, "error");
    EXPECT_EQ(t.number(k, "frame"), 1.0);  // 000001, read back as a number
    EXPECT_EQ(t.text(k, "outliers"), "");  // unknown for a real view
    EXPECT_EQ(t.text(k, "mesh_status"), "ok") << t.text(k, "method");
    // The gelatin box and the mug: 14 and 16 cm diagonals of YCB-Video's model points.
    EXPECT_GT(*t.number(k, "bbox_diagonal_m"), 0.1);
    EXPECT_LT(*t.number(k, "bbox_diagonal_m"), 0.2);
    if (t.text(k, "method") == "cloud") continue;
    // Every mesh lies within a few centimetres of the annotated surface (half of the model's
    // points within 2 cm): the view, the table frame and the pose agree.
    EXPECT_LT(*t.number(k, "dev_median_m"), 0.02) << t.text(k, "object") << t.text(k, "method");
  }
  EXPECT_TRUE(fs::exists(dir / "figures/deviation_shift_footprint.png"));
}

}  // namespace
}  // namespace tabletop::testing
