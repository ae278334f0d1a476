// The icp-recognition study through the `tabletop` command: the CI config runs with a row per
// (view, target, initial pose, model), consistent pose errors and recognition tables; results
// do not depend on --jobs; a noise-free view and a dense model register to the true pose; the
// YCB scans load.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <map>

#include "../cli_util.hpp"
#include "../data_root.hpp"
#include "tabletop/core/table.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

fs::path run_ci(int jobs) { return run_ci_config("icp-recognition", jobs); }

Table read(const fs::path& p) { return Table::from_csv(slurp(p), p.string()); }

// Runs the config `yaml` as <name>.yaml in a fresh folder (with the data root when given) and
// returns its run directory; the run must succeed.
fs::path run_config(const std::string& name, const std::string& yaml,
                    const fs::path& data_root = {}) {
  const fs::path root = fresh_dir("icp_" + name + "_" + std::to_string(::getpid()));
  const fs::path cfg = root / (name + ".yaml");
  write_text(cfg, yaml);
  std::vector<std::string> args{"run", cfg.string(), "--out", (root / "out").string(), "-q"};
  if (!data_root.empty()) args.insert(args.end(), {"--data-root", data_root.string()});
  const CliResult r = run_tabletop(args, root / "io");
  EXPECT_EQ(r.status, 0) << r.err;
  return root / "out/icp-recognition" / name;
}

TEST(IcpRecognitionCi, EveryViewHasEveryRegistration) {
  const fs::path dir = run_ci(1);
  const Table t = read(dir / "trials.csv");
  // 4 objects x 2 orientations x 3 targets x (3 conditions x 4 models + 2 x 2 sweep poses).
  ASSERT_EQ(t.size(), 4u * 2u * 3u * (3u * 4u + 4u));
  for (std::size_t r = 0; r < t.size(); ++r) {
    ASSERT_EQ(t.text(r, "status"), "ok") << t.text(r, "error");
    const double mse = *t.number(r, "mse_m2");
    EXPECT_GE(mse, 0.0);
    EXPECT_GE(*t.number(r, "iterations"), 1.0);
    EXPECT_EQ(*t.number(r, "queries"), *t.number(r, "points") * (*t.number(r, "iterations") + 1));
    const bool is_true = t.text(r, "true_model") == "1";
    EXPECT_EQ(is_true, t.text(r, "model") == t.text(r, "object"));
    if (t.text(r, "init_kind") == "sweep") {
      EXPECT_TRUE(is_true);
    }
    if (!is_true) {
      EXPECT_FALSE(t.number(r, "adds_m"));
      continue;
    }
    const double adds = *t.number(r, "adds_m"), add = *t.number(r, "add_m");
    EXPECT_LE(adds, add + 1e-12);  // the closest point is never farther than the same point
    EXPECT_EQ(t.text(r, "pose_ok") == "1", adds < 0.1 * *t.number(r, "diameter_m"));
    // From the true pose every target keeps the true model within a centimetre (ADD-S).
    if (t.text(r, "init") == "gt") {
      EXPECT_LT(adds, 0.01) << t.text(r, "object") << " " << t.text(r, "target");
    }
  }
  // Every view is decided once per target and condition.
  const Table conf = read(dir / "tables/confusion.csv");
  std::map<std::string, double> views;
  for (std::size_t r = 0; r < conf.size(); ++r)
    views[conf.text(r, "target") + "/" + conf.text(r, "init")] += *conf.number(r, "count");
  EXPECT_EQ(views.size(), 9u);
  for (const auto& [k, n] : views) EXPECT_EQ(n, 8.0) << k;
  const Table rec = read(dir / "tables/recognition.csv");
  ASSERT_EQ(rec.size(), 9u);
  for (std::size_t r = 0; r < rec.size(); ++r) {
    const double k = *rec.number(r, "correct"), n = *rec.number(r, "n");
    EXPECT_EQ(n, 8.0);
    EXPECT_NEAR(*rec.number(r, "rate"), k / n, 1e-12);
    EXPECT_LE(*rec.number(r, "ci95_low"), k / n);
    EXPECT_GE(*rec.number(r, "ci95_high"), k / n);
    // Merging can and can_lying never loses a correct decision.
    EXPECT_GE(*rec.number(r, "correct_merged"), k);
  }
  for (const char* f :
       {"tables/pose.csv", "tables/recognition_table.csv", "tables/f1.csv",
        "tables/paired_tests.csv", "tables/basin.csv", "timing/registration_time.csv",
        "figures/confusion_p45.png", "figures/pose_error_gt.png",
        "figures/basin_add_shift_0_03.png", "figures/basin_adds_shift_0.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
}

TEST(IcpRecognitionCi, IsByteIdenticalAtOneAndTwoJobs) {
  EXPECT_EQ(slurp(run_ci(1) / "trials.csv"), slurp(run_ci(2) / "trials.csv"));
  EXPECT_EQ(slurp(run_ci(1) / "tables/recognition.csv"),
            slurp(run_ci(2) / "tables/recognition.csv"));
}

TEST(IcpRecognition, NoiseFreeViewAndDenseModelRegisterToTheTruePose) {
  // Without stereo noise or mismatches the original cloud from the true pose stays at the
  // truth, and what error remains is the model's sampling: for points spread uniformly (a
  // Poisson process of density rho on the surface) the squared distance from a surface point to
  // the nearest sample has mean 1 / (pi rho). 20,000 samples on the tea box (13 x 7.5 x 7 cm,
  // area 0.0482 m^2): 0.77 mm^2.
  const Table t = read(
      run_config("noise_free",
                 "study: icp-recognition\nobjects: [box_tea]\norientations_deg: [30]\n"
                 "view:\n  disparity_noise_px: 0\n  outlier_fraction: 0\nmodel:\n  points: 20000\n"
                 "icp:\n  data_points: 0\ntargets: [original]\ninit:\n  yaw_deg: [0]\n") /
      "trials.csv");
  ASSERT_EQ(t.size(), 1u);
  const double area = 2 * (0.13 * 0.075 + 0.13 * 0.07 + 0.075 * 0.07);
  const double expected = area / (3.14159265358979323846 * 20000);
  EXPECT_NEAR(*t.number(0, "mse_m2"), expected, 0.1 * expected);
  EXPECT_LT(*t.number(0, "trans_err_m"), 1e-3);  // 1 mm
  EXPECT_LT(*t.number(0, "rot_err_deg"), 0.5);
}

TEST(IcpRecognitionYcb, RegistersAScannedPowerDrill) {
  const fs::path root_data = test_data_root();
  const fs::path mesh = root_data / "ycb_meshes/YcbPowerDrill/mesh.obj";
  if (!fs::exists(mesh)) GTEST_SKIP() << "recorded data absent (" << mesh << "); set TABLETOP_DATA";
  const Table t =
      read(run_config("ycb",
                      "study: icp-recognition\nobjects: [YcbPowerDrill, YcbMustardBottle]\n"
                      "orientations_deg: [0]\nview:\n  cloud_stride: 2\nmodel:\n  points: 1000\n"
                      "icp:\n  data_points: 500\n",
                      root_data) /
           "trials.csv");
  ASSERT_EQ(t.size(), 2u * 3u * 3u * 2u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t.text(k, "true_model") != "1" || t.text(k, "init") != "gt") continue;
    EXPECT_LT(*t.number(k, "adds_m"), 0.01) << t.text(k, "object") << " " << t.text(k, "target");
  }
}

TEST(IcpRecognitionRecorded, RegistersTheYcbVideoObjectsOnTheirTablePlane) {
  const fs::path root_data = test_data_root();
  if (!fs::exists(root_data / "ycb_video/frames"))
    GTEST_SKIP() << "recorded data absent (" << root_data << "); set TABLETOP_DATA";
  const fs::path dir = run_config("rec",
                                  "study: icp-recognition\nsource: recorded\ntargets: [original]\n"
                                  "recognition: false\noutput:\n  write_clouds: true\n",
                                  root_data);
  const Table t = read(dir / "trials.csv");
  // 7 labelled objects in the two frames x 3 conditions, the true model only.
  ASSERT_EQ(t.size(), 7u * 3u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    ASSERT_EQ(t.text(k, "status"), "ok") << t.text(k, "error");
    if (t.text(k, "init") != "gt") continue;
    // The real cloud of the object, in the frame's table frame, stays within a centimetre of
    // the annotated pose.
    EXPECT_LT(*t.number(k, "adds_m"), 0.01) << t.text(k, "object");
  }
  // The objects stand on the fitted table: their points lie above it (flying pixels at the
  // edges aside) and below 30 cm.
  const std::string csv = slurp(dir / "clouds/025_mug_000001.csv");
  const Table c = Table::from_csv(csv, "mug.csv");
  std::size_t below = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double z = *c.number(k, "z");
    below += z < -0.005;
    EXPECT_LT(z, 0.3);
  }
  EXPECT_LT(below, c.size() / 100);
}

}  // namespace
}  // namespace tabletop::testing
