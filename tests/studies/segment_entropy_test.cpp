// Study 4 without and through the CLI: its options and cross-key checks, the trial grid over the
// sources, a synthetic scene as the robot sees it (the fitted table frame, touching pairs from
// the generator's placements), the repair methods on it, and the CI config end to end (its
// committed reference is compared in ci_reference_test.cpp).
#include <set>

#include <gtest/gtest.h>

#include "../cli_util.hpp"
#include "../data_root.hpp"
#include "aggregation_util.hpp"
#include "options_util.hpp"
#include "segment_entropy/aggregate.hpp"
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
  EXPECT_NE(check_message("detection:\n  train_per_class: 2\n")
                .find("detection.svm.folds: 5 folds of 2 x detection.train_per_class = 4"),
            std::string::npos);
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
    if (seen_a && seen_b && r.placement != Placement::kInFrontOf) {
      EXPECT_NE(std::find(s.touching.begin(), s.touching.end(), pair), s.touching.end())
          << placement_name(r.placement) << " " << r.a << "-" << r.b;
    }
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

// The purity rule judges a hypothesis by the points the segmenter can see: an object with 3 of
// its 10 points within the table's margin is whole in a hypothesis of its 7 visible points
// (coverage 7 / 7), which counting every point (7 / 10 < 0.8) would call a fragment.
TEST(SegmentEntropyScenes, CoverageCountsOnlyThePointsAboveTheTable) {
  SceneData s;
  for (int i = 0; i < 16; ++i) {
    s.points.emplace_back(0.01F * static_cast<float>(i), 0.0F, i < 3 ? 0.01F : 0.05F);
    s.object.push_back(i < 10 ? 0 : 1);  // object 0: points 0-9, object 1: 10-15
    if (i >= 3) s.above.push_back(i);
  }
  const std::vector<int> seen = seen_objects(s);
  EXPECT_EQ(seen[0], -1);
  EXPECT_EQ(seen[3], 0);
  EXPECT_EQ(seen[12], 1);
  segment::PurityParams purity;
  purity.min_object_points = 5;
  const std::vector<int> visible{3, 4, 5, 6, 7, 8, 9};
  EXPECT_EQ(segment::hypothesis_truth(visible, seen, purity).kind,
            segment::HypothesisKind::kCorrect);
  EXPECT_EQ(segment::hypothesis_truth(visible, s.object, purity).kind,
            segment::HypothesisKind::kFragment);
}

// The curves table of a run's segments, without rows.
Table empty_curves() {
  return Table(std::vector<std::string>{
      "trial", "source", "scene", "segment", "kind", "truth", "orientation", "n_points", "hue",
      "bb_voxels", "grid_voxels", "bb_x", "bb_y", "bb_z", "grid_x", "grid_y", "grid_z"});
}

// Segments whose hue entropy alone tells the classes apart (incorrect: higher), the rest noise.
void add_segments(Table& curves, const std::string& source, const std::string& kind, int correct,
                  int incorrect, Rng& rng) {
  for (int i = 0; i < correct + incorrect; ++i) {
    const bool wrong = i >= correct;
    std::vector<Cell> row{std::int64_t{0},
                          source,
                          std::string("scene 0"),
                          std::int64_t{i},
                          kind,
                          std::string(wrong ? "incorrect" : "correct"),
                          std::int64_t{-1},
                          std::int64_t{500},
                          (wrong ? 0.6 : 0.2) + 0.1 * rng.uniform()};
    for (int f = 0; f < 8; ++f) row.push_back(rng.uniform());
    curves.add_row(row);
  }
}

// Too few recorded pairs for splits of their own: trained on synthetic, tested on all of them;
// a test set with too few of a class is reported as skipped, not scored.
TEST(SegmentEntropyAggregate, RecordedSegmentsAreScoredByTheSyntheticClassifier) {
  const Params p = resolve(
      "sources: [synthetic, mosd]\ndetection:\n  train_per_class: 6\n  splits: 2\n"
      "  min_test_per_class: 3\n  svm:\n    log2_c: [1]\n    log2_gamma: [-1, 1]\n"
      "    folds: 3\n");
  const Options o = options().parse(p);
  harness::TrialTables tt;
  tt.curves = empty_curves();
  Rng rng(5);
  add_segments(tt.curves, "synthetic", "object", 12, 10, rng);
  add_segments(tt.curves, "mosd", "object", 9, 4, rng);   // 4 pairs: no splits of its own
  add_segments(tt.curves, "mosd", "cluster", 5, 2, rng);  // 2 merged clusters: below 3
  const harness::Aggregation agg = aggregate(o, tt);
  const Table& d = testing::table_named(agg, "detection");
  std::set<std::string> evaluations;
  for (std::size_t r = 0; r < d.size(); ++r) evaluations.insert(d.text(r, "evaluation"));
  EXPECT_EQ(evaluations, (std::set<std::string>{"synthetic", "mosd (trained on synthetic)"}));
  for (std::size_t r = 0; r < d.size(); ++r) {
    if (d.text(r, "evaluation") != "mosd (trained on synthetic)") continue;
    EXPECT_EQ(d.number(r, "n_correct"), 9);
    EXPECT_EQ(d.number(r, "n_incorrect"), 4);
    if (d.text(r, "feature_set") == "hue") {
      EXPECT_GT(*d.number(r, "auc_decision_mean"), 0.99);
    }
  }
  EXPECT_NE(agg.notes_markdown.find("No detection: mosd has 9 correct and 4 incorrect"),
            std::string::npos);
  EXPECT_NE(agg.notes_markdown.find("mosd clusters (trained on synthetic): the test set has 5 "
                                    "correct and 2 incorrect"),
            std::string::npos)
      << agg.notes_markdown;
}

// The detection splits are drawn from the run's seed, once per evaluation: two feature sets with
// the same values are scored on the same splits and libsvm folds (so their AUCs pair split by
// split), and another seed draws other splits.
TEST(SegmentEntropyAggregate, FeatureSetsShareTheRunsSplits) {
  const Params p = resolve(
      "sources: [synthetic]\ndetection:\n  train_per_class: 6\n  splits: 3\n"
      "  min_test_per_class: 3\n  svm:\n    log2_c: [-1, 1]\n    log2_gamma: [-1, 1]\n"
      "    folds: 3\n");
  const Options o = options().parse(p);
  harness::TrialTables tt;
  tt.curves = empty_curves();
  Rng rng(7);
  for (int i = 0; i < 30; ++i) {
    const bool wrong = i >= 16;
    const double hue = (wrong ? 0.5 : 0.3) + 0.3 * rng.uniform();  // overlapping classes
    std::vector<Cell> row{
        std::int64_t{0},  std::string("synthetic"), std::string("scene 0"),
        std::int64_t{i},  std::string("object"),    std::string(wrong ? "incorrect" : "correct"),
        std::int64_t{-1}, std::int64_t{500},        hue};
    for (int f = 0; f < 8; ++f) row.push_back(f == 5 ? hue : rng.uniform());  // grid_x = hue
    tt.curves.add_row(row);
  }
  const auto splits_of = [&](std::uint64_t seed, const std::string& feature_set) {
    tt.seed = seed;
    const harness::Aggregation agg = aggregate(o, tt);
    const Table& s = testing::table_named(agg, "detection_splits");
    std::vector<std::vector<double>> rows;
    for (std::size_t r = 0; r < s.size(); ++r) {
      if (s.text(r, "feature_set") != feature_set) continue;
      rows.push_back({*s.number(r, "split"), *s.number(r, "c"), *s.number(r, "gamma"),
                      *s.number(r, "cv_accuracy"), *s.number(r, "auc_decision"),
                      *s.number(r, "auc_probability")});
    }
    return rows;
  };
  const auto hue = splits_of(1, "hue");
  ASSERT_EQ(hue.size(), 3u);
  EXPECT_EQ(splits_of(1, "grid_x"), hue);
  EXPECT_NE(splits_of(2, "hue"), hue);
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
