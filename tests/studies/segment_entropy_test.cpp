// Study 4 without and through the CLI: its options and cross-key checks, the trial grid over the
// sources, a synthetic scene as the robot sees it (the fitted table frame, touching pairs from
// the generator's placements), the repair methods on it, and the CI config end to end (its
// committed reference is compared in ci_reference_test.cpp).
#include <gtest/gtest.h>

#include "../cli_util.hpp"
#include "../data_root.hpp"
#include "aggregation_util.hpp"
#include "options_util.hpp"
#include "segment_entropy/methods.hpp"
#include "segment_entropy/options.hpp"
#include "segment_entropy/plan.hpp"
#include "segment_entropy/scenes.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/segment/hypotheses.hpp"

namespace tabletop::studies::segment_entropy {
namespace {

namespace fs = std::filesystem;

Params resolve(const std::string& yaml) { return testing::resolve_options(options(), yaml); }

std::string check_message(const std::string& yaml) {
  return testing::check_message(options(), &check, yaml);
}

TEST(SegmentEntropyOptions, ParseAndCheckAcrossKeys) {
  const Options o = options().parse(
      resolve("scenes: 5\nscene:\n  placements: [on_top_of]\nrepair:\n  methods: [none]\n"));
  EXPECT_EQ(o.scenes, 5);
  EXPECT_EQ(o.scene.placements, std::vector<std::string>{"on_top_of"});
  EXPECT_EQ(o.repair.methods, std::vector<std::string>{"none"});
  EXPECT_EQ(o.sources, std::vector<std::string>{"synthetic"});
  EXPECT_EQ(check_message("scene:\n  min_objects: 3\n  max_objects: 2\n"),
            "test.yaml:3: scene.max_objects: 2 is below scene.min_objects (3)");
  EXPECT_EQ(check_message("features:\n  grid_size_m: 0.405\n"),
            "test.yaml:2: features.grid_size_m: 0.405 is not a whole number (at most 400) of "
            "features.grid_cell_m = 0.01");
  EXPECT_EQ(check_message("scenes: 3\nexample_scene: 3\n"),
            "test.yaml:2: example_scene: 3 is not below scenes (3)");
  EXPECT_THROW(resolve("repair:\n  methods: [clickz]\n"), ConfigError);
  EXPECT_THROW(resolve("sources: [kinect]\n"), ConfigError);
}

TEST(SegmentEntropyScene, TheRobotSeesTheObjectsAboveItsFittedTable) {
  Options o;
  const synth::ColouredScene cs = synthetic_scene(o, 3, "scene", 0);
  const SceneData s = render_scene(cs, o, 99, "scene 0");
  ASSERT_EQ(s.points.size(), s.colours.size());
  ASSERT_EQ(s.points.size(), s.object.size());
  ASSERT_FALSE(s.above.empty());
  // Points above the fitted table are object points, up to the stereo noise of the table: at
  // 1.2 m the depth noise is about 9 mm, so about 1% of the table's points rise above 2 cm.
  int on_objects = 0;
  for (int i : s.above) on_objects += s.object[i] >= 0;
  EXPECT_GT(on_objects, static_cast<int>(0.9 * s.above.size()));
  // Table points lie on the fitted plane z = 0: their median height is within the noise.
  std::vector<double> table_z;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (s.object[i] < 0) table_z.push_back(std::abs(static_cast<double>(s.points[i].z())));
  ASSERT_FALSE(table_z.empty());
  std::nth_element(table_z.begin(), table_z.begin() + table_z.size() / 2, table_z.end());
  EXPECT_LT(table_z[table_z.size() / 2], 0.01);
  // Objects placed against each other touch in the points (the gap is below 4 mm).
  for (const synth::Relation& r : cs.relations) {
    const auto pair = std::make_pair(std::min(r.a, r.b), std::max(r.a, r.b));
    const bool seen_a = std::count(s.object.begin(), s.object.end(), r.a) > 50;
    const bool seen_b = std::count(s.object.begin(), s.object.end(), r.b) > 50;
    if (seen_a && seen_b && r.placement != Placement::kInFrontOf)
      EXPECT_NE(std::find(s.touching.begin(), s.touching.end(), pair), s.touching.end())
          << placement_name(r.placement) << " " << r.a << "-" << r.b;
  }
}

TEST(SegmentEntropyPlan, ScenesPerSource) {
  const Params p = resolve("scenes: 3\nrepair:\n  methods: [none, clicks]\n");
  const auto plan = make_plan(options().parse(p), p, {});
  ASSERT_EQ(plan->num_trials(), 3u);
  EXPECT_EQ(plan->key_columns(), (std::vector<std::string>{"source", "scene"}));
  EXPECT_EQ(plan->trial_key(2),
            (std::vector<Cell>{std::string("synthetic"), std::string("scene 2")}));
  EXPECT_EQ(plan->inner_key_columns(), std::vector<std::string>{"method"});
}

TEST(SegmentEntropyCi, RunsWritesTheTablesAndIsByteIdenticalAtOneAndTwoJobs) {
  const fs::path dir = testing::run_ci_config("segment-entropy", 1);
  for (const char* f : {"tables/detection.csv", "tables/segments.csv", "tables/repair.csv",
                        "tables/repair_paired.csv", "tables/example_confusion.csv",
                        "tables/example_f1.csv", "report.md"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(testing::slurp(dir / "report.md").find("robot: I see"), std::string::npos);
  EXPECT_EQ(testing::slurp(dir / "trials.csv"),
            testing::slurp(testing::run_ci_config("segment-entropy", 2) / "trials.csv"));
  EXPECT_EQ(testing::slurp(dir / "curves.csv"),
            testing::slurp(testing::run_ci_config("segment-entropy", 2) / "curves.csv"));
}

TEST(SegmentEntropyRecorded, AMosdSceneHasObjectsColoursAndTouchingPairs) {
  const fs::path file = tabletop::testing::test_data_root() / "mosd/learn/learn20.pcd";
  if (!fs::exists(file)) GTEST_SKIP() << "recorded data absent (" << file << "); set TABLETOP_DATA";
  const Options o;
  const SceneData s = mosd_scene(file, o, 2011);
  ASSERT_FALSE(s.above.empty());
  int labelled = 0;
  for (int i : s.above) labelled += s.object[i] >= 0;
  EXPECT_GT(labelled, static_cast<int>(s.above.size() / 2));
  // learn 17-24 are stacked boxes: some objects touch.
  EXPECT_FALSE(s.touching.empty());
}

TEST(SegmentEntropyRecorded, MissingYcbFolderIsAConfigError) {
  const fs::path root = testing::fresh_dir("segment_entropy_missing");
  const fs::path config = root / "bad.yaml";
  testing::write_text(config,
                      "study: segment-entropy\nsources: [ycb_video]\nrecorded:\n"
                      "  ycb_video_dir: /nonexistent/ycb\n");
  const testing::CliResult r =
      testing::run_tabletop({"run", config.string(), "--out", (root / "out").string()}, root);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("recorded.ycb_video_dir"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root / "out/segment-entropy"));
}

}  // namespace
}  // namespace tabletop::studies::segment_entropy
