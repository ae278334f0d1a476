// The bad-config catalogue: every invalid config is one line on stderr naming file:line, the key
// path, the value and the constraint; exit status 2; no run directory created.
#include <gtest/gtest.h>

#include "../cli_util.hpp"
#include "../data_root.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

const std::string kGpKeys =
    "kernels, likelihood, free_samples, max_occupied_samples, sampling, optimise, "
    "max_iterations, init";
const std::string kTopKeys = "study, seed, source, scenes, scene, camera, gp, eval, recorded";

struct BadConfig {
  std::string name;
  std::string yaml;                // the config file's text
  std::vector<std::string> extra;  // extra command-line arguments
  std::string message;             // expected error; "FILE" stands for the config's path, "DATA"
                                   // for the data root
  bool needs_data = false;         // skipped without the recorded data
};

// Test names in ctest show the case's name, not its bytes.
void PrintTo(const BadConfig& c, std::ostream* os) { *os << c.name; }

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size())
    s.replace(pos, from.size(), to);
  return s;
}

class BadConfigTest : public ::testing::TestWithParam<BadConfig> {};

TEST_P(BadConfigTest, FailsWithOneExactLineAndStatus2) {
  const BadConfig& c = GetParam();
  const fs::path data = test_data_root();
  if (c.needs_data && !fs::exists(data / "ycb_video"))
    GTEST_SKIP() << "recorded data absent (" << data << "); set TABLETOP_DATA";
  const fs::path dir = fresh_dir("badcfg_" + c.name);
  const fs::path cfg = dir / "bad.yaml";
  write_text(cfg, c.yaml);
  std::vector<std::string> args{"run", cfg.string(), "--out", (dir / "results").string(), "-q"};
  args.insert(args.end(), c.extra.begin(), c.extra.end());
  const CliResult r = run_tabletop(args, dir / "io");
  EXPECT_EQ(r.status, 2) << r.err;
  const std::string expected = replace_all(replace_all(c.message, "FILE", cfg.string()), "DATA",
                                           fs::weakly_canonical(data).string());
  EXPECT_EQ(r.err, "tabletop: error: " + expected + "\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir / "results")) << "a run directory was created";
}

const std::string kHead = "study: occupancy-kernels\nseed: 1\nscenes: 2\n";

INSTANTIATE_TEST_SUITE_P(
    Catalogue, BadConfigTest,
    ::testing::Values(
        BadConfig{
            "unknown_top_key",
            "study: occupancy-kernels\nseed: 1\nscenez: 2\n",
            {},
            "FILE:3: scenez: unknown key; did you mean 'scenes'? (valid keys: " + kTopKeys + ")"},
        BadConfig{
            "unknown_nested_key",
            kHead + "gp:\n  kernal: [SE]\n",
            {},
            "FILE:5: gp.kernal: unknown key; did you mean 'gp.kernels'? (valid keys under 'gp': " +
                kGpKeys + ")"},
        BadConfig{"kernel_typo",
                  kHead + "gp:\n  kernels: [SE, SEard]\n",
                  {},
                  "FILE:5: gp.kernels: 'SEard' is not one of SE, SEARD, Mat1, Mat3, Mat5, RQ, NN; "
                  "did you "
                  "mean 'SEARD'?"},
        BadConfig{"likelihood_typo",
                  kHead + "gp:\n  likelihood: probti\n",
                  {},
                  "FILE:5: gp.likelihood: 'probti' is not one of probit, logistic; did you mean "
                  "'probit'?"},
        BadConfig{"int_not_a_number",
                  "study: occupancy-kernels\nseed: 1\nscenes: ten\n",
                  {},
                  "FILE:3: scenes: 'ten' is not an integer"},
        BadConfig{"int_given_a_fraction",
                  "study: occupancy-kernels\nseed: 1\nscenes: 2.5\n",
                  {},
                  "FILE:3: scenes: '2.5' is not an integer"},
        BadConfig{"int_out_of_range",
                  "study: occupancy-kernels\nseed: 1\nscenes: 0\n",
                  {},
                  "FILE:3: scenes: 0 is out of range [1, 100000]"},
        BadConfig{"float_out_of_range",
                  kHead + "camera:\n  fov_deg: 200\n",
                  {},
                  "FILE:5: camera.fov_deg: 200 is out of range [1, 179]"},
        BadConfig{"float_not_a_number",
                  kHead + "camera:\n  p_hit: high\n",
                  {},
                  "FILE:5: camera.p_hit: 'high' is not a finite number"},
        BadConfig{"bool_not_a_bool",
                  kHead + "gp:\n  optimise: yes\n",
                  {},
                  "FILE:5: gp.optimise: 'yes' is not a boolean (true or false)"},
        BadConfig{"set_but_unused",
                  kHead + "recorded:\n  dir: my/clouds\n",
                  {},
                  "FILE:5: recorded.dir: is set but unused: it applies only when source is "
                  "'recorded', and source is 'synthetic'"},
        BadConfig{"empty_list",
                  kHead + "gp:\n  free_samples: []\n",
                  {},
                  "FILE:5: gp.free_samples: is an empty list; give at least one value"},
        BadConfig{"duplicate_list_element",
                  kHead + "gp:\n  kernels: [SE, NN, SE]\n",
                  {},
                  "FILE:5: gp.kernels: 'SE' is listed twice"},
        BadConfig{"list_element_out_of_range",
                  kHead + "gp:\n  free_samples: [200, 0]\n",
                  {},
                  "FILE:5: gp.free_samples: 0 is out of range [1, 100000]"},
        BadConfig{"section_given_a_scalar",
                  kHead + "gp: 3\n",
                  {},
                  "FILE:4: gp: is a section; expected a mapping of: " + kGpKeys},
        BadConfig{"scalar_given_a_list",
                  "study: occupancy-kernels\nseed: [1, 2]\n",
                  {},
                  "FILE:2: seed: expected a single int, got a list"},
        BadConfig{"null_value",
                  "study: occupancy-kernels\nseed:\nscenes: 2\n",
                  {},
                  "FILE:2: seed: has no value"},
        BadConfig{"missing_study",
                  "seed: 1\nscenes: 2\n",
                  {},
                  "FILE: study: missing; every config names its study"},
        BadConfig{"unknown_study",
                  "study: occupancy\nseed: 1\n",
                  {},
                  "FILE: study: 'occupancy' is not one of occupancy-kernels, haptic-exploration, "
                  "height-maps, segment-entropy, shape-completion, icp-recognition, shape-context, "
                  "example"},
        BadConfig{"empty_file", "", {}, "FILE: the config is empty"},
        BadConfig{
            "not_a_mapping", "- study\n- seed\n", {}, "FILE: the config must be a mapping of keys"},
        BadConfig{"yaml_syntax",
                  "study: occupancy-kernels\ngp: [SE\n",
                  {},
                  "FILE:3: YAML syntax error: end of sequence flow not found"},
        BadConfig{"sizes_inverted",
                  kHead + "scene:\n  min_size_cells: 9\n",
                  {},
                  "FILE:5: scene.min_size_cells: 9 is larger than scene.max_size_cells (8)"},
        BadConfig{"example_scene_missing",
                  kHead + "eval:\n  example_scene: 5\n",
                  {},
                  "FILE:5: eval.example_scene: 5 is not a scene (scenes: 2)"},
        BadConfig{"example_kernel_not_run",
                  kHead + "gp:\n  kernels: [SE]\neval:\n  example_kernel: NN\n",
                  {},
                  "FILE:7: eval.example_kernel: 'NN' is not in gp.kernels"},
        BadConfig{
            "override_unknown_key",
            kHead,
            {"--set", "gp.kernal=SE"},
            "--set: gp.kernal: unknown key; did you mean 'gp.kernels'? (valid keys under 'gp': " +
                kGpKeys + ")"},
        BadConfig{"override_bad_value",
                  kHead,
                  {"--set", "scenes=abc"},
                  "--set: scenes: 'abc' is not an integer"},
        BadConfig{"override_without_value",
                  kHead,
                  {"--set", "scenes"},
                  "--set scenes: expected key=value"},
        BadConfig{"jobs_zero", kHead, {"--jobs", "0"}, "--jobs 0: must be >= 1"},
        BadConfig{"shape_unknown_object",
                  "study: shape-completion\nobjects: [box_tea, teapot]\n",
                  {},
                  "FILE:2: objects: 'teapot' is not a known object (box_cereal, "
                  "box_cereal_lying, box_tea, can, can_lying, bottle, bottle_lying, cup, mug, "
                  "YcbBanana, YcbCrackerBox, YcbFoamBrick, YcbGelatinBox, YcbMasterChefCan, "
                  "YcbMustardBottle, YcbPottedMeatCan, YcbPowerDrill, YcbScissors, "
                  "YcbTomatoSoupCan), ycb_video/<model> or a mesh file (.obj, .ply, .stl, .off)"},
        BadConfig{"shape_ycb_video_model_missing",
                  "study: shape-completion\nobjects: [ycb_video/999_nothing]\n",
                  {},
                  "FILE:2: objects: 'ycb_video/999_nothing': no YCB-Video model "
                  "DATA/ycb_video/models/999_nothing/points.xyz",
                  true},
        BadConfig{
            "shape_recorded_dir_missing",
            "study: shape-completion\nsource: recorded\nrecorded:\n  dir: /nonexistent/ycbv\n",
            {},
            "FILE:4: recorded.dir: '/nonexistent/ycbv' has no frames/ and models/ folders"},
        BadConfig{"shape_recorded_orientations_unused",
                  "study: shape-completion\nsource: recorded\norientations_deg: [0]\n",
                  {},
                  "FILE:3: orientations_deg: is set but unused: it applies only when source is "
                  "'synthetic', and source is 'recorded'"},
        BadConfig{"shape_recorded_example_frame",
                  "study: shape-completion\nsource: recorded\neval:\n  example_frame: '999999'\n",
                  {},
                  "FILE:4: eval.example_frame: '999999' is not a frame of the views (7 frames, "
                  "e.g. 000001)",
                  true},
        BadConfig{"shape_plaus_max_at_half",
                  "study: shape-completion\nsymmetry:\n  plaus_max: 0.5\n",
                  {},
                  "FILE:3: symmetry.plaus_max: must be above 0.5 (a far point's plausibility), "
                  "is 0.5"},
        BadConfig{"icp_plaus_max_at_half",
                  "study: icp-recognition\nsymmetry:\n  plaus_max: 0.5\n",
                  {},
                  "FILE:3: symmetry.plaus_max: must be above 0.5 (a far point's plausibility), "
                  "is 0.5"},
        BadConfig{"shape_object_twice",
                  "study: shape-completion\nobjects: [box_tea, box_tea]\n",
                  {},
                  "FILE:2: objects: 'box_tea' is listed twice"},
        BadConfig{"shape_example_object_missing",
                  "study: shape-completion\nobjects: [box_tea]\neval:\n  example_object: mug\n",
                  {},
                  "FILE:4: eval.example_object: 'mug' is not in objects (box_tea)"},
        BadConfig{"shape_mesh_file_missing",
                  "study: shape-completion\nobjects: [/nonexistent/teapot.obj]\n",
                  {},
                  "/nonexistent/teapot.obj: no such mesh file"},
        BadConfig{"shape_mesh_without_faces",
                  "study: shape-completion\nobjects: [" TABLETOP_TEST_DATA_DIR
                  "/mesh_no_faces.off]\n",
                  {},
                  TABLETOP_TEST_DATA_DIR "/mesh_no_faces.off: cannot read mesh: OFF: There are no "
                                         "valid faces"},
        BadConfig{"shape_poisson_depth_out_of_range",
                  "study: shape-completion\nmesh:\n  poisson_depths: [5, 11]\n",
                  {},
                  "FILE:3: mesh.poisson_depths: 11 is out of range [1, 10]"},
        BadConfig{"icp_condition_twice",
                  "study: icp-recognition\ninit:\n  yaw_deg: [0, 45, 45]\n",
                  {},
                  "FILE:3: init.yaw_deg: '45' is listed twice"},
        BadConfig{"icp_unknown_target",
                  "study: icp-recognition\ntargets: [original, mirrored]\n",
                  {},
                  "FILE:2: targets: 'mirrored' is not one of original, completed, weighted"},
        BadConfig{"icp_sweep_key_without_sweep",
                  "study: icp-recognition\nsweep:\n  yaw_deg: [90]\n",
                  {},
                  "FILE:3: sweep.yaw_deg: is set but unused: it applies only when sweep.run is "
                  "'true', and sweep.run is 'false'"},
        BadConfig{"icp_recorded_dir_missing",
                  "study: icp-recognition\nsource: recorded\nrecorded:\n  dir: /nonexistent/ycbv\n",
                  {},
                  "FILE:4: recorded.dir: '/nonexistent/ycbv' has no frames/ and models/ folders"},
        BadConfig{"icp_view_key_for_recorded",
                  "study: icp-recognition\nsource: recorded\nview:\n  cloud_stride: 2\n",
                  {},
                  "FILE:4: view.cloud_stride: is set but unused: it applies only when source is "
                  "'synthetic', and source is 'recorded'"},
        BadConfig{"grasp_unknown_training_set",
                  "study: shape-context\ntraining_sets: [pencils, teapots]\n",
                  {},
                  "FILE:2: training_sets: 'teapots' is not one of pencils, mugs_cups, "
                  "pencils_erasers_martini, pencils_mugs"},
        BadConfig{"segment_unknown_repair",
                  "study: segment-entropy\nrepair:\n  methods: [none, lasso]\n",
                  {},
                  "FILE:3: repair.methods: 'lasso' is not one of none, clicks, dialog"},
        BadConfig{
            "segment_unknown_placement",
            "study: segment-entropy\nscene:\n  placements: [beside]\n",
            {},
            "FILE:3: scene.placements: 'beside' is not one of next_to, in_front_of, on_top_of"},
        BadConfig{"segment_grid_not_whole_cells",
                  "study: segment-entropy\nfeatures:\n  grid_size_m: 0.405\n",
                  {},
                  "FILE:3: features.grid_size_m: 0.405 is not a whole number (at most 400) of "
                  "features.grid_cell_m = 0.01"},
        BadConfig{"segment_wrong_rate_above_one",
                  "study: segment-entropy\nrepair:\n  oracle:\n    wrong_rate: 1.5\n",
                  {},
                  "FILE:4: repair.oracle.wrong_rate: 1.5 is out of range [0, 1]"},
        BadConfig{"haptic_unknown_strategy",
                  "study: haptic-exploration\nstrategies: [stc, prm_u4]\n",
                  {},
                  "FILE:2: strategies: 'prm_u4' is not one of stc, prm_u1, prm_u2, prm_u3"},
        BadConfig{"haptic_delta_zero",
                  "study: haptic-exploration\nroadmap:\n  delta: 0\n",
                  {},
                  "FILE:3: roadmap.delta: 0 is not in (0, 1]"},
        BadConfig{"haptic_delta_above_one",
                  "study: haptic-exploration\nroadmap:\n  delta: 1.5\n",
                  {},
                  "FILE:3: roadmap.delta: 1.5 is out of range [0, 1]"},
        BadConfig{"haptic_budget_zero",
                  "study: haptic-exploration\nbudget: 0\n",
                  {},
                  "FILE:2: budget: 0 is out of range [1, 100000]"},
        BadConfig{"haptic_report_step_beyond_budget",
                  "study: haptic-exploration\nbudget: 100\neval:\n  report_steps: [50, 200]\n",
                  {},
                  "FILE:4: eval.report_steps: 200 is beyond the budget (100)"},
        BadConfig{"haptic_kernel_not_offered",
                  "study: haptic-exploration\ngp:\n  kernels: [SE, NN]\n",
                  {},
                  "FILE:3: gp.kernels: 'NN' is not one of SE, SEARD"},
        BadConfig{"haptic_scene_key_for_recorded",
                  "study: haptic-exploration\nsource: recorded\nscenes: 5\n",
                  {},
                  "FILE:3: scenes: is set but unused: it applies only when source is "
                  "'synthetic', and source is 'recorded'"},
        BadConfig{
            "haptic_recorded_dir_missing",
            "study: haptic-exploration\nsource: recorded\nrecorded:\n  dir: /nonexistent/mosd\n",
            {},
            "FILE:4: recorded.dir: '/nonexistent/mosd' is not a directory"},
        BadConfig{
            "height_exploration_budget_not_multiple",
            "study: height-maps\nmode: exploration\nexploration:\n  budget: 120\n  every: 50\n",
            {},
            "FILE:4: exploration.budget: 120 is not a multiple of exploration.every (50)"},
        BadConfig{"height_exploration_delta_zero",
                  "study: height-maps\nmode: exploration\nexploration:\n  roadmap:\n    delta: 0\n",
                  {},
                  "FILE:5: exploration.roadmap.delta: 0 is not in (0, 1]"},
        BadConfig{"height_exploration_key_in_prediction_mode",
                  "study: height-maps\nexploration:\n  budget: 100\n",
                  {},
                  "FILE:3: exploration.budget: is set but unused: it applies only when mode is "
                  "'exploration', and mode is 'prediction'"},
        BadConfig{"height_unknown_mode",
                  "study: height-maps\nmode: explore\n",
                  {},
                  "FILE:2: mode: 'explore' is not one of prediction, exploration"},
        BadConfig{"grasp_unknown_model",
                  "study: shape-context\nmodels: [SCSVM, SCLog]\n",
                  {},
                  "FILE:2: models: 'SCLog' is not one of SCOrigSVM, SCSVM, OrigSVM, OrigLog"},
        BadConfig{
            "recorded_dir_missing",
            "study: occupancy-kernels\nsource: recorded\nrecorded:\n  dir: /nonexistent/clouds\n",
            {},
            "FILE:4: recorded.dir: '/nonexistent/clouds' is not a directory"}),
    [](const auto& info) { return info.param.name; });

TEST(BadInput, MissingConfigFile) {
  const fs::path dir = fresh_dir("badcfg_missing_file");
  const CliResult r = run_tabletop({"run", (dir / "nope.yaml").string(), "-q"}, dir / "io");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "tabletop: error: " + (dir / "nope.yaml").string() + ": no such config file\n");
}

TEST(BadInput, RecordedFolderWithoutClouds) {
  const fs::path dir = fresh_dir("badcfg_empty_folder");
  fs::create_directories(dir / "clouds");
  const fs::path cfg = dir / "rec.yaml";
  write_text(cfg, "study: occupancy-kernels\nsource: recorded\nrecorded:\n  dir: " +
                      (dir / "clouds").string() + "\n");
  const CliResult r =
      run_tabletop({"run", cfg.string(), "--out", (dir / "results").string(), "-q"}, dir / "io");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find((dir / "clouds").string()), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "results" / "occupancy-kernels"));
}

TEST(BadInput, RecordedFolderWithAGarbageCloud) {
  const fs::path dir = fresh_dir("badcfg_garbage_cloud");
  write_text(dir / "clouds" / "scene0.pcd", "this is not a point cloud\n");
  const fs::path cfg = dir / "rec.yaml";
  write_text(cfg, "study: occupancy-kernels\nsource: recorded\nrecorded:\n  dir: " +
                      (dir / "clouds").string() + "\n");
  const CliResult r =
      run_tabletop({"run", cfg.string(), "--out", (dir / "results").string(), "-q"}, dir / "io");
  EXPECT_EQ(r.status, 2);
  const std::string last_line = r.err.substr(r.err.rfind("tabletop: error: "));
  EXPECT_EQ(
      last_line.rfind("tabletop: error: " + (dir / "clouds" / "scene0.pcd").string() + ": ", 0), 0u)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "results" / "occupancy-kernels"));
}

// A one-kernel occupancy-kernels config of `scenes` 16 x 16 scenes: seconds to run.
std::string tiny_occupancy(int scenes) {
  return "study: occupancy-kernels\nscenes: " + std::to_string(scenes) +
         "\nscene:\n  cols: 16\n  rows: 16\n  objects: 2\ngp:\n  kernels: [SE]\n"
         "  free_samples: [20]\n  max_occupied_samples: 10\n";
}

TEST(BadInput, ExistingRunIsNotOverwrittenWithoutForce) {
  const fs::path dir = fresh_dir("badcfg_existing_run");
  const fs::path cfg = dir / "tiny.yaml";
  write_text(cfg, tiny_occupancy(1));
  const std::string out = (dir / "results").string();
  const fs::path run_dir = dir / "results" / "occupancy-kernels" / "tiny";
  fs::create_directories(run_dir);
  write_text(run_dir / "keep.txt", "old results");
  const CliResult r = run_tabletop({"run", cfg.string(), "--out", out, "-q"}, dir / "io");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "tabletop: error: " + run_dir.string() +
                       ": the run directory exists; choose another --name or pass --force\n");
  EXPECT_EQ(slurp(run_dir / "keep.txt"), "old results");
  const CliResult forced =
      run_tabletop({"run", cfg.string(), "--out", out, "-q", "--force"}, dir / "io2");
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_FALSE(fs::exists(run_dir / "keep.txt"));
  EXPECT_TRUE(fs::exists(run_dir / "trials.csv"));
}

// A run ends with its headline table (the study's own, from tables/), its time and its report;
// -q leaves them out.
TEST(Cli, RunEndsWithTheHeadlineTableTimeAndReport) {
  const fs::path dir = fresh_dir("cli_summary");
  const fs::path cfg = dir / "tiny.yaml";
  write_text(cfg, tiny_occupancy(2));
  const fs::path run_dir = dir / "results" / "occupancy-kernels" / "tiny";
  const CliResult r =
      run_tabletop({"run", cfg.string(), "--out", (dir / "results").string()}, dir / "io");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string table = slurp(run_dir / "tables" / "kernel_table.md");
  EXPECT_NE(r.err.find("\nAUC of the unobserved cells per kernel (kernel_table): Mean ± std across "
                       "scenes"),
            std::string::npos)
      << r.err;
  EXPECT_NE(table.find("| kernel | 20 free samples |"), std::string::npos) << table;
  EXPECT_NE(r.err.find(table), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("occupancy-kernels tiny: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("; report: " + (run_dir / "report.md").string() + "\n"), std::string::npos)
      << r.err;
  const CliResult quiet = run_tabletop(
      {"run", cfg.string(), "--out", (dir / "results").string(), "-q", "--force"}, dir / "io2");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

// recorded.max_scenes means the same in every study that reads recorded folders: 0, all files
// (height-maps had defaulted to 5).
TEST(Cli, RecordedMaxScenesDefaultsToAllInEveryStudy) {
  const fs::path dir = fresh_dir("cli_max_scenes");
  for (const char* study :
       {"occupancy-kernels", "haptic-exploration", "height-maps", "segment-entropy"}) {
    const CliResult r = run_tabletop({"describe", study}, dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("recorded.max_scenes  (int, default 0, [0, 100000]"), std::string::npos)
        << study << ": " << r.out;
  }
}

TEST(Cli, DescribeListsEveryKeyWithTypeDefaultAndRange) {
  const fs::path dir = fresh_dir("cli_describe");
  const CliResult r = run_tabletop({"describe", "occupancy-kernels"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("gp.kernels  (list of string, default [SE, SEARD, Mat1, Mat3, Mat5, RQ, "
                       "NN], one of SE, SEARD, Mat1, Mat3, Mat5, RQ, NN)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("scenes  (int, default 100, [1, 100000], only when source is synthetic)"),
            std::string::npos)
      << r.out;
}

TEST(Cli, ListNamesTheStudyAndItsConfigs) {
  const fs::path dir = fresh_dir("cli_list");
  const CliResult r = run_tabletop({"list"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("occupancy-kernels"), std::string::npos);
  EXPECT_NE(r.out.find("paper.yaml"), std::string::npos);
  EXPECT_NE(r.out.find("ci.yaml"), std::string::npos);
}

TEST(Cli, UnknownStudyForDescribe) {
  const fs::path dir = fresh_dir("cli_describe_bad");
  const CliResult r = run_tabletop({"describe", "kernels"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "tabletop: error: describe: study: 'kernels' is not one of occupancy-kernels, "
            "haptic-exploration, height-maps, segment-entropy, shape-completion, icp-recognition, "
            "shape-context, "
            "example\n");
}

// A misspelt study is suggested (letter case, one edit in four letters, swapped neighbours).
TEST(Cli, MisspeltStudyIsSuggested) {
  const fs::path dir = fresh_dir("cli_describe_typo");
  for (const auto& [typed, meant] :
       {std::pair<std::string, std::string>{"heightmaps", "height-maps"},
        {"Shape-Context", "shape-context"},
        {"icp-recogintion", "icp-recognition"}}) {
    const CliResult r = run_tabletop({"describe", typed}, dir);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("; did you mean '" + meant + "'?\n"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace tabletop::testing
