// `tabletop export` and `tabletop score`: a built-in method's exported predictions scored as an
// outside method reproduce its rows exactly; the exported files hold what a method may see and
// nothing else; and every refusal of score is one line naming the file, exit 2, nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "../cli_util.hpp"
#include "../data_root.hpp"
#include "tabletop/core/table.hpp"
#include "tabletop/io/grasp_images.hpp"
#include "tabletop/io/mesh_io.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

fs::path config_of(const std::string& study) {
  return fs::path(TABLETOP_SOURCE_DIR) / "experiments" / study / "ci.yaml";
}

class External : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = per_test_dir("external");
    env_ = without_figures(root_);
  }
  CliResult tabletop(const std::vector<std::string>& args) {
    return run_tabletop(args, root_ / "io", env_);
  }
  // Exports `study`'s ci.yaml with a built-in method's predictions; returns the bundle.
  fs::path bundle(const std::string& study, const std::string& method,
                  const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"export",
                                  config_of(study).string(),
                                  "--out",
                                  (root_ / ("bundle-" + study)).string(),
                                  "--predictions-of",
                                  method,
                                  "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = tabletop(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return root_ / ("bundle-" + study);
  }
  CliResult score(const std::string& study, const fs::path& bundle, const fs::path& predictions,
                  const std::string& method = "outside",
                  const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{
        "score",         config_of(study).string(),    "--bundle", bundle.string(),
        "--predictions", predictions.string(),         "--method", method,
        "--out",         (root_ / "results").string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return tabletop(args);
  }
  // Exports `config` (with `extra` settings) with `predictions_of`'s predictions to root_/b and
  // scores them as the outside method `method` (results under root_/results); the status of
  // each step is checked.
  void export_and_score(const fs::path& config, const std::string& predictions_of,
                        const std::string& method, const std::vector<std::string>& extra) {
    std::vector<std::string> args{
        "export",           config.string(), "--out", (root_ / "b").string(),
        "--predictions-of", predictions_of,  "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    CliResult r = tabletop(args);
    ASSERT_EQ(r.status, 0) << r.err;
    args = {"score",
            config.string(),
            "--bundle",
            (root_ / "b").string(),
            "--predictions",
            (root_ / "b" / "predictions" / predictions_of).string(),
            "--method",
            method,
            "--out",
            (root_ / "results").string(),
            "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    r = tabletop(args);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  // A copy of a predictions folder, root_/name, to damage for a refusal.
  fs::path copy_of(const fs::path& predictions, const std::string& name) {
    const fs::path p = root_ / name;
    fs::copy(predictions, p, fs::copy_options::recursive);
    return p;
  }
  void expect_refused(const CliResult& r, const std::string& message) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "tabletop: error: " + message + "\n");
    EXPECT_FALSE(fs::exists(root_ / "results")) << "score wrote something";
  }
  fs::path root_;
  std::vector<std::string> env_;
};

// trials.csv rows by (key without the method, method) -> the cells of `columns`.
std::map<std::pair<std::string, std::string>, std::vector<std::string>> rows_of(
    const fs::path& trials, const std::string& method_column, const std::vector<std::string>& keys,
    const std::vector<std::string>& columns) {
  const PlainCsv csv = read_plain_csv(trials);
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> out;
  for (const auto& cells : csv.rows) {
    std::string key;
    for (const auto& k : keys) key += cells[csv.column(k)] + "|";
    std::vector<std::string> values;
    for (const auto& c : columns) values.push_back(cells[csv.column(c)]);
    out[{key, cells[csv.column(method_column)]}] = values;
  }
  return out;
}

void expect_same_rows(const fs::path& trials, const std::string& method_column,
                      const std::vector<std::string>& keys, const std::vector<std::string>& columns,
                      const std::string& builtin, const std::string& outside) {
  const auto rows = rows_of(trials, method_column, keys, columns);
  int compared = 0;
  for (const auto& [key, values] : rows) {
    if (key.second != builtin) continue;
    const auto other = rows.find({key.first, outside});
    ASSERT_NE(other, rows.end()) << key.first;
    EXPECT_EQ(other->second, values) << key.first;
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

// The header line of a CSV.
std::string header_of(const fs::path& csv) {
  const std::string text = slurp(csv);
  return text.substr(0, text.find('\n'));
}

TEST_F(External, ExampleBuiltInPredictionsScoredAsAnOutsideMethodGiveItsRowsExactly) {
  const fs::path b = bundle("example", "gp");
  const CliResult r = score("example", b, b / "predictions" / "gp", "gp_outside");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path run = root_ / "results" / "example" / "ci-gp_outside";
  EXPECT_EQ(r.out, run.string() + "\n");
  expect_same_rows(run / "trials.csv", "method", {"scene", "camera_height_m"},
                   {"status", "n_cells", "n_seen", "rmse_hidden_m", "rmse_all_m"}, "gp",
                   "gp_outside");
  EXPECT_NE(slurp(run / "manifest.json").find("\"external_method\""), std::string::npos);
}

TEST_F(External, OccupancyBuiltInPredictionsScoredAsAnOutsideMethodGiveItsRowsExactly) {
  const fs::path b = bundle("occupancy-kernels", "SE");
  const CliResult r = score("occupancy-kernels", b, b / "predictions" / "SE", "SE_outside");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path run = root_ / "results" / "occupancy-kernels" / "ci-SE_outside";
  expect_same_rows(run / "trials.csv", "kernel", {"scene", "n_free"},
                   {"status", "n_train", "n_train_occupied", "auc_all", "auc_unobserved",
                    "auc_observed", "camera_auc_all", "camera_auc_unobserved"},
                   "SE", "SE_outside");
  // The outside method is one more kernel in the study's own tables.
  EXPECT_NE(slurp(run / "tables" / "kernel_table.csv").find("SE_outside"), std::string::npos);
  EXPECT_NE(slurp(run / "tables" / "paired_kernels.csv").find("SE_outside"), std::string::npos);
}

TEST_F(External, HeightMapsBuiltInPredictionsScoredAsAnOutsideMethodGiveItsRowsExactly) {
  const fs::path b = bundle("height-maps", "sod_confidence");
  const CliResult r = score("height-maps", b, b / "predictions" / "sod_confidence", "sod_outside");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path run = root_ / "results" / "height-maps" / "ci-sod_outside";
  // MSLL too: the exported file carries the predictive variance.
  expect_same_rows(run / "trials.csv", "method", {"scene", "resolution", "recognition"},
                   {"status", "coverage", "smse_pred_obs", "smse_pred_truth_observed",
                    "smse_pred_truth_all", "msll_all", "msll_observed"},
                   "sod_confidence", "sod_outside");
  // The fused map holds no truth: unknown cells have neither a height nor a variance.
  const nlohmann::json m = nlohmann::json::parse(slurp(b / "bundle.json"));
  for (const auto& unit : m.at("units")) {
    const PlainCsv map = read_plain_csv(b / "units" / unit.at("id").get<std::string>() / "map.csv");
    EXPECT_EQ(map.header, (std::vector<std::string>{"w", "v", "x_m", "y_m", "known", "height_m",
                                                    "variance_m2"}));
    int unknown = 0;
    for (const auto& row : map.rows) {
      if (row[map.column("known")] != "0") continue;
      EXPECT_EQ(row[map.column("height_m")], "nan");
      EXPECT_EQ(row[map.column("variance_m2")], "nan");
      ++unknown;
    }
    EXPECT_GT(unknown, 0);
  }
}

// Per view (object, orientation) of a shape-completion trials.csv: the cells of `columns` in the
// row of `search` and `method`.
std::map<std::string, std::vector<std::string>> shape_rows(
    const fs::path& trials, const std::string& search, const std::string& method,
    const std::vector<std::string>& columns) {
  const PlainCsv csv = read_plain_csv(trials);
  std::map<std::string, std::vector<std::string>> out;
  for (const auto& cells : csv.rows) {
    if (cells[csv.column("search")] != search || cells[csv.column("method")] != method) continue;
    std::vector<std::string> values;
    for (const auto& c : columns) values.push_back(cells[csv.column(c)]);
    out[cells[csv.column("object")] + "|" + cells[csv.column("orientation_deg")]] = values;
  }
  return out;
}

TEST_F(External, ShapeCompletionBuiltInMeshesScoredAsAnOutsideMethodGiveTheirRowsExactly) {
  const fs::path b = bundle("shape-completion", "delaunay", {"--predictions-of", "shift/poisson5"});
  // Every score of a mesh: its deviation from the true surface, faces, vertices, centroid.
  const std::vector<std::string> scores{"mesh_status",     "faces",     "vertices",
                                        "dev_min_m",       "dev_q1_m",  "dev_median_m",
                                        "dev_q3_m",        "dev_max_m", "dev_mean_m",
                                        "dev_median_norm", "outliers",  "centroid_error_pct",
                                        "bbox_diagonal_m"};
  struct Case {
    std::string predictions, search, method, outside;
  };
  for (const Case& c : {Case{"delaunay", "none", "delaunay", "delaunay_outside"},
                        Case{"shift/poisson5", "shift", "poisson5", "poisson_outside"}}) {
    const CliResult r = score("shape-completion", b, b / "predictions" / c.predictions, c.outside);
    ASSERT_EQ(r.status, 0) << r.err;
    const fs::path trials =
        root_ / "results" / "shape-completion" / ("ci-" + c.outside) / "trials.csv";
    const auto builtin = shape_rows(trials, c.search, c.method, scores);
    const auto outside = shape_rows(trials, "none", c.outside, scores);
    EXPECT_EQ(builtin.size(), 6u);  // 3 objects x 2 orientations
    EXPECT_EQ(outside, builtin) << c.predictions;
    // The outside method saw the whole view: its points are the cloud's.
    EXPECT_EQ(shape_rows(trials, "none", c.outside, {"points"}),
              shape_rows(trials, "none", "cloud", {"points"}));
  }
}

TEST_F(External, RecordedViewsExportAndScoreLikeSyntheticOnes) {
  const fs::path data = test_data_root();
  if (!fs::exists(data / "ycb_video"))
    GTEST_SKIP() << "recorded data absent (" << data << "); set TABLETOP_DATA";
  const fs::path config =
      fs::path(TABLETOP_SOURCE_DIR) / "experiments" / "shape-completion" / "recorded.yaml";
  export_and_score(config, "delaunay", "outside",
                   {"--set", "symmetry.searches=[shift]", "--set", "mesh.poisson_depths=[5]"});
  const PlainCsv csv =
      read_plain_csv(root_ / "results" / "shape-completion" / "recorded-outside" / "trials.csv");
  std::map<std::string, std::vector<std::string>> builtin, outside;
  for (const auto& cells : csv.rows) {
    std::vector<std::string> values;
    for (const char* c :
         {"mesh_status", "faces", "dev_median_m", "dev_max_m", "centroid_error_pct"})
      values.push_back(cells[csv.column(c)]);
    const std::string key = cells[csv.column("object")] + "|" + cells[csv.column("frame")];
    if (cells[csv.column("method")] == "delaunay") builtin[key] = values;
    if (cells[csv.column("method")] == "outside") outside[key] = values;
  }
  EXPECT_EQ(builtin.size(), 7u);  // the two frames' labelled objects
  EXPECT_EQ(outside, builtin);
}

// The cells of one CSV column, parsed as numbers.
std::vector<double> numbers_of(const PlainCsv& csv, const std::string& column) {
  std::vector<double> v;
  for (const auto& row : csv.rows)
    v.push_back(std::strtod(row[csv.column(column)].c_str(), nullptr));
  return v;
}

// Exploration mode: a unit is a trial's checkpoint, the fused map as the exploration (whose path
// depends on the confidence-subset GP only) left it at that step.
TEST_F(External, HeightMapsExplorationCheckpointsExportAndScoreExactly) {
  const std::vector<std::string> exploration{
      "--set", "mode=exploration",      "--set", "gp.methods=[sod_confidence,nearest,trivial]",
      "--set", "exploration.budget=40", "--set", "exploration.every=20"};
  export_and_score(config_of("height-maps"), "sod_confidence", "sod_outside", exploration);
  const fs::path run = root_ / "results" / "height-maps" / "ci-sod_outside";
  expect_same_rows(run / "trials.csv", "method", {"scene", "resolution", "recognition"},
                   {"status", "n_known_final", "steps", "stop", "plans", "smse_all_camera",
                    "smse_all_final", "msll_all_camera", "msll_all_final", "smse_unseen_camera",
                    "smse_unseen_final", "msll_unseen_final"},
                   "sod_confidence", "sod_outside");
  // Three checkpoints per trial; the map at step 0 is the prediction mode's map; cells only
  // become known as the finger measures them.
  const fs::path prediction = bundle("height-maps", "sod_confidence");
  const nlohmann::json b = nlohmann::json::parse(slurp(root_ / "b" / "bundle.json"));
  ASSERT_EQ(b.at("units").size(), 2u * 2u * 3u);  // scenes x recognition x steps 0, 20, 40
  std::map<std::string, double> known_before;
  for (const auto& unit : b.at("units")) {
    const std::string id = unit.at("id");
    const fs::path map = root_ / "b" / "units" / id / "map.csv";
    const std::string trial = id.substr(0, id.rfind("+step="));
    const std::string step = id.substr(id.rfind('=') + 1);
    if (step == "0") {
      EXPECT_EQ(slurp(map), slurp(prediction / "units" / trial / "map.csv")) << id;
    }
    double known = 0;
    for (double k : numbers_of(read_plain_csv(map), "known")) known += k;
    if (step != "0") {
      EXPECT_GE(known, known_before[trial]) << id;
    }
    known_before[trial] = known;
  }
}

// A recorded cloud has no truth behind its occluders: it is scored on hold-outs of its observed
// cells (k folds, and each virtual camera's shadows). A unit is a (scene, hold-out); the held
// cells are as unknown to the method as cells never seen.
TEST_F(External, RecordedOccupancyHoldOutsExportHiddenCellsAndScoreExactly) {
  const fs::path data = test_data_root();
  if (!fs::exists(data / "mosd"))
    GTEST_SKIP() << "recorded data absent (" << data << "); set TABLETOP_DATA";
  const fs::path config =
      fs::path(TABLETOP_SOURCE_DIR) / "experiments" / "occupancy-kernels" / "mosd.yaml";
  export_and_score(
      config, "SE", "SE_outside",
      {"--set", "recorded.max_scenes=2", "--set", "gp.kernels=[SE,Mat3]", "--set",
       "gp.free_samples=[100]", "--set", "recorded.cell_size_m=0.02", "--set", "recorded.folds=3"});
  const fs::path run = root_ / "results" / "occupancy-kernels" / "mosd-SE_outside";
  expect_same_rows(run / "trials.csv", "kernel", {"scene", "n_free"},
                   {"status", "n_observed", "n_occluded", "auc_heldout", "baseline_auc_heldout",
                    "mean_p_occluded", "n_shadow", "n_occupied_shadow", "auc_shadow"},
                   "SE", "SE_outside");
  EXPECT_NE(slurp(run / "tables" / "paired_kernels.csv").find("SE_outside"), std::string::npos);
  // Every observed cell is hidden by exactly one fold; a hidden cell carries no evidence; the
  // training cells are observed in their unit.
  const nlohmann::json b = nlohmann::json::parse(slurp(root_ / "b" / "bundle.json"));
  std::map<std::string, std::vector<int>> seen_by_folds;  // per scene: folds observing a cell
  int folds = 0, shadows = 0;
  for (const auto& unit : b.at("units")) {
    const std::string split = unit.at("key").at("split");
    const fs::path dir = root_ / "b" / "units" / unit.at("id").get<std::string>();
    const PlainCsv cells = read_plain_csv(dir / "cells.csv");
    const std::vector<double> observed = numbers_of(cells, "observed"),
                              p = numbers_of(cells, "p_sensor");
    for (std::size_t c = 0; c < observed.size(); ++c)
      if (observed[c] == 0) {
        EXPECT_EQ(p[c], 0.5) << unit.at("id") << " cell " << c;
      }
    const PlainCsv train = read_plain_csv(dir / "training.csv");
    const nlohmann::json grid = nlohmann::json::parse(slurp(dir / "grid.json"));
    const auto w = numbers_of(train, "w"), v = numbers_of(train, "v");
    for (std::size_t r = 0; r < w.size(); ++r)
      EXPECT_EQ(observed[static_cast<std::size_t>(v[r]) * grid.at("cols").get<std::size_t>() +
                         static_cast<std::size_t>(w[r])],
                1)
          << unit.at("id") << " training row " << r;
    if (split.rfind("fold", 0) != 0) {
      ++shadows;
      continue;
    }
    ++folds;
    std::vector<int>& seen = seen_by_folds[unit.at("key").at("scene")];
    seen.resize(observed.size());
    for (std::size_t c = 0; c < observed.size(); ++c) seen[c] += observed[c] == 1;
  }
  EXPECT_EQ(folds, 2 * 3);
  EXPECT_GT(shadows, 0);
  for (const auto& [scene, seen] : seen_by_folds) {
    std::set<int> counts(seen.begin(), seen.end());
    EXPECT_EQ(counts, (std::set<int>{0, 2})) << scene;  // never seen, or seen by 2 of 3 folds
  }
}

TEST_F(External, RecordedHeightMapHoldOutsExportHiddenCellsAndScoreExactly) {
  const fs::path data = test_data_root();
  if (!fs::exists(data / "mosd"))
    GTEST_SKIP() << "recorded data absent (" << data << "); set TABLETOP_DATA";
  const fs::path config =
      fs::path(TABLETOP_SOURCE_DIR) / "experiments" / "height-maps" / "recorded.yaml";
  export_and_score(config, "sod_confidence", "sod_outside",
                   {"--set", "recorded.max_scenes=2", "--set", "recorded.cell_size_m=0.02", "--set",
                    "gp.methods=[sod_confidence,nearest]"});
  const fs::path run = root_ / "results" / "height-maps" / "recorded-sod_outside";
  // MSLL too: the exported file carries the predictive variance.
  expect_same_rows(run / "trials.csv", "method", {"scene"},
                   {"status", "n_observed", "coverage_heldout", "smse_heldout", "msll_heldout",
                    "n_shadow", "coverage_shadow", "smse_shadow", "msll_shadow"},
                   "sod_confidence", "sod_outside");
  const nlohmann::json b = nlohmann::json::parse(slurp(root_ / "b" / "bundle.json"));
  std::map<std::string, std::vector<int>> known_by_folds;
  for (const auto& unit : b.at("units")) {
    const PlainCsv map =
        read_plain_csv(root_ / "b" / "units" / unit.at("id").get<std::string>() / "map.csv");
    const std::vector<double> known = numbers_of(map, "known");
    for (std::size_t c = 0; c < known.size(); ++c) {
      if (known[c] != 0) continue;
      EXPECT_EQ(map.rows[c][map.column("height_m")], "nan");
      EXPECT_EQ(map.rows[c][map.column("variance_m2")], "nan");
    }
    if (unit.at("key").at("split").get<std::string>().rfind("fold", 0) != 0) continue;
    std::vector<int>& seen = known_by_folds[unit.at("key").at("scene")];
    seen.resize(known.size());
    for (std::size_t c = 0; c < known.size(); ++c) seen[c] += known[c] == 1;
  }
  ASSERT_EQ(known_by_folds.size(), 2u);
  for (const auto& [scene, seen] : known_by_folds)  // recorded.yaml: 3 folds
    EXPECT_EQ(std::set<int>(seen.begin(), seen.end()), (std::set<int>{0, 2})) << scene;
}

TEST_F(External, ShapeCompletionExportsTheSeenViewWithNormalsAndNoSurface) {
  const fs::path b = bundle("shape-completion", "delaunay");
  const nlohmann::json m = nlohmann::json::parse(slurp(b / "bundle.json"));
  ASSERT_EQ(m.at("units").size(), 6u);
  for (const auto& unit : m.at("units")) {
    const fs::path dir = b / "units" / unit.at("id").get<std::string>();
    std::vector<std::string> files;
    for (const auto& f : unit.at("files")) files.push_back(f.at("path"));
    EXPECT_EQ(files,
              (std::vector<std::string>{"camera.json", "depth.npy", "mask.npy", "view.ply"}));
    // A point cloud (no faces), every normal a unit vector facing the camera centre.
    const io::PlyContent view = io::read_ply(dir / "view.ply");
    const nlohmann::json camera = nlohmann::json::parse(slurp(dir / "camera.json"));
    const Eigen::Vector3d eye(camera.at("eye_m")[0], camera.at("eye_m")[1], camera.at("eye_m")[2]);
    EXPECT_TRUE(view.faces.empty());
    ASSERT_EQ(view.normals.size(), view.vertices.size());
    ASSERT_GT(view.vertices.size(), 100u);
    for (std::size_t k = 0; k < view.vertices.size(); ++k) {
      EXPECT_NEAR(view.normals[k].norm(), 1.0, 1e-9) << k;
      EXPECT_GE(view.normals[k].dot(eye - view.vertices[k]), 0.0) << k;
    }
    // The depth image and the mask every method is given; each point of the view is one of
    // the mask's pixels at its depth (the seen points, not the object's surface).
    const int w = camera.at("width"), h = camera.at("height");
    const std::string depth = slurp(dir / "depth.npy"), mask = slurp(dir / "mask.npy");
    const std::string shape = "'shape': (" + std::to_string(h) + ", " + std::to_string(w) + ")";
    ASSERT_EQ(depth.substr(0, 6), "\x93NUMPY");
    ASSERT_NE(depth.find("'descr': '<f4'"), std::string::npos);
    ASSERT_NE(depth.find(shape), std::string::npos) << depth.substr(0, 128);
    ASSERT_NE(mask.find("'descr': '|u1'"), std::string::npos);
    const auto body = [](const std::string& npy) {  // after the header its length gives
      return 10 + static_cast<std::size_t>(static_cast<unsigned char>(npy[8])) +
             256 * static_cast<std::size_t>(static_cast<unsigned char>(npy[9]));
    };
    ASSERT_EQ(depth.size(), body(depth) + 4 * static_cast<std::size_t>(w * h));
    ASSERT_EQ(mask.size(), body(mask) + static_cast<std::size_t>(w * h));
    Eigen::Matrix4d pose;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) pose(r, c) = camera.at("camera_from_table")[r][c];
    for (std::size_t k = 0; k < view.vertices.size(); ++k) {
      const Eigen::Vector3d p = (pose * view.vertices[k].homogeneous()).head<3>();
      const long u = std::lround(camera.at("fx").get<double>() * p.x() / p.z() +
                                 camera.at("cx").get<double>());
      const long v = std::lround(camera.at("fy").get<double>() * p.y() / p.z() +
                                 camera.at("cy").get<double>());
      ASSERT_TRUE(u >= 0 && u < w && v >= 0 && v < h) << k;
      const std::size_t pixel = static_cast<std::size_t>(v * w + u);
      EXPECT_EQ(mask[body(mask) + pixel], 1) << k;
      float z = 0;
      std::memcpy(&z, depth.data() + body(depth) + 4 * pixel, 4);
      EXPECT_NEAR(z, p.z(), 1e-5) << k;
    }
  }
}

TEST_F(External, ScoreRefusesAMeshThatDoesNotLoadOrHasNoTriangles) {
  const fs::path b = bundle("shape-completion", "delaunay");
  const std::string unit = "object=can+orientation_deg=90";
  auto copy = [&](const std::string& name) {
    return copy_of(b / "predictions" / "delaunay", name);
  };
  const fs::path garbage = copy("garbage");
  write_text(garbage / unit / "mesh.ply", "not a mesh\n");
  expect_refused(score("shape-completion", b, garbage),
                 (garbage / unit / "mesh.ply").string() +
                     ":1: invalid PLY header: the first line is not 'ply'");
  const fs::path cloud = copy("cloud");
  fs::copy_file(b / "units" / unit / "view.ply", cloud / unit / "mesh.ply",
                fs::copy_options::overwrite_existing);
  const std::size_t n = io::read_ply(cloud / unit / "mesh.ply").vertices.size();
  expect_refused(score("shape-completion", b, cloud), (cloud / unit / "mesh.ply").string() +
                                                          ": no triangles (" + std::to_string(n) +
                                                          " vertices); a mesh is expected");
  const fs::path nan = copy("nan");
  write_text(nan / unit / "mesh.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
             "property double z\nelement face 1\nproperty list uchar int vertex_indices\n"
             "end_header\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n");
  expect_refused(score("shape-completion", b, nan),
                 (nan / unit / "mesh.ply").string() + ": vertex 1 has a non-finite coordinate");
  const fs::path out_of_range = copy("index");
  write_text(out_of_range / unit / "mesh.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
             "property double z\nelement face 1\nproperty list uchar int vertex_indices\n"
             "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  expect_refused(score("shape-completion", b, out_of_range),
                 (out_of_range / unit / "mesh.ply").string() +
                     ": invalid PLY body: face 0 has vertex index 3, outside 0..2");
  const fs::path missing = copy("missing");
  fs::remove(missing / unit / "mesh.ply");
  expect_refused(score("shape-completion", b, missing),
                 (missing / unit / "mesh.ply").string() + ": no such PLY file");
  expect_refused(score("shape-completion", b, b / "predictions" / "delaunay", "delaunay"),
                 "--method delaunay: a method of shape-completion has that name");
}

TEST_F(External, IcpBuiltInRegistrationsScoredAsAnOutsideMethodGiveTheirRowsExactly) {
  const fs::path b = bundle("icp-recognition", "original");
  const CliResult r = score("icp-recognition", b, b / "predictions" / "original", "icp_outside");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path run = root_ / "results" / "icp-recognition" / "ci-icp_outside";
  // The condition rows: every model from every initial pose (the sweep is not exported).
  const PlainCsv csv = read_plain_csv(run / "trials.csv");
  const std::vector<std::string> scores{"status",      "init_yaw_deg", "true_model", "mse_m2",
                                        "rot_err_deg", "trans_err_m",  "add_m",      "adds_m",
                                        "diameter_m",  "pose_ok"};
  std::map<std::string, std::vector<std::string>> builtin, outside;
  for (const auto& cells : csv.rows) {
    if (cells[csv.column("init_kind")] != "condition") continue;
    std::string key;
    for (const char* k : {"object", "orientation_deg", "init", "model"})
      key += cells[csv.column(k)] + "|";
    std::vector<std::string> values;
    for (const auto& c : scores) values.push_back(cells[csv.column(c)]);
    if (cells[csv.column("target")] == "original") builtin[key] = values;
    if (cells[csv.column("target")] == "icp_outside") outside[key] = values;
  }
  EXPECT_EQ(builtin.size(), 8u * 3u * 4u);  // views x initial poses x models
  EXPECT_EQ(outside, builtin);
  // The recognition by lowest fitness is the study's own: the same rates as the built-in target.
  const PlainCsv rates = read_plain_csv(run / "tables" / "recognition.csv");
  std::map<std::string, std::vector<std::string>> by_target;
  for (const auto& cells : rates.rows)
    by_target[cells[rates.column("target")]].push_back(cells[rates.column("init")] + " " +
                                                       cells[rates.column("correct")]);
  ASSERT_EQ(by_target.count("icp_outside"), 1u);
  EXPECT_EQ(by_target["icp_outside"], by_target["original"]);
}

TEST_F(External, IcpExportsTheViewTheStartsAndTheModelDatabase) {
  const fs::path b = bundle("icp-recognition", "original");
  const nlohmann::json m = nlohmann::json::parse(slurp(b / "bundle.json"));
  std::vector<std::string> shared;
  for (const auto& f : m.at("shared")) shared.push_back(f.at("path"));
  EXPECT_EQ(shared, (std::vector<std::string>{"models/box_tea.ply", "models/can.ply",
                                              "models/can_lying.ply", "models/mug.ply"}));
  for (const auto& f : shared) {
    const io::PlyContent model = io::read_ply(b / "shared" / f);
    EXPECT_EQ(model.vertices.size(), 1000u) << f;  // model.points
    EXPECT_TRUE(model.faces.empty()) << f;
  }
  ASSERT_EQ(m.at("units").size(), 8u);
  for (const auto& unit : m.at("units")) {
    const fs::path dir = b / "units" / unit.at("id").get<std::string>();
    std::vector<std::string> files;
    for (const auto& f : unit.at("files")) files.push_back(f.at("path"));
    EXPECT_EQ(files, (std::vector<std::string>{"camera.json", "depth.npy", "mask.npy", "starts.csv",
                                               "view.ply"}));
    // Every model from every condition (3 x 4), each start a rigid pose; no truth column.
    const PlainCsv starts = read_plain_csv(dir / "starts.csv");
    EXPECT_EQ(starts.header,
              (std::vector<std::string>{"model", "init", "m00", "m01", "m02", "m03", "m10", "m11",
                                        "m12", "m13", "m20", "m21", "m22", "m23"}));
    ASSERT_EQ(starts.rows.size(), 12u);
    std::map<std::string, int> per_model;
    for (const auto& row : starts.rows) {
      ++per_model[row[0]];
      Eigen::Matrix3d rot;
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c)
          rot(a, c) = std::stod(row[static_cast<std::size_t>(2 + 4 * a + c)]);
      EXPECT_LT((rot.transpose() * rot - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    }
    EXPECT_EQ(per_model, (std::map<std::string, int>{
                             {"box_tea", 3}, {"can", 3}, {"can_lying", 3}, {"mug", 3}}));
  }
}

// A view with too few points has no input (status.json): no prediction is written or expected
// for it, and its trial fails as it does without an outside method.
TEST_F(External, UnitsWithoutAViewExpectNoPrediction) {
  const std::vector<std::string> far{"--set", "view.distance_m=3", "--set", "view.cloud_stride=8"};
  const fs::path b = bundle("icp-recognition", "original", far);
  const nlohmann::json m = nlohmann::json::parse(slurp(b / "bundle.json"));
  int without = 0;
  for (const auto& unit : m.at("units")) {
    const std::string id = unit.at("id");
    const bool none = fs::exists(b / "units" / id / "status.json");
    without += none;
    EXPECT_EQ(fs::exists(b / "predictions" / "original" / id), !none) << id;
    if (none) {
      EXPECT_EQ(slurp(b / "units" / id / "status.json"), "{\"status\": \"too_few_points\"}\n");
    }
  }
  EXPECT_EQ(without, 3);  // of 8 views at 3 m with every 8th pixel
  const CliResult r = score("icp-recognition", b, b / "predictions" / "original", "outside", far);
  ASSERT_EQ(r.status, 0) << r.err;
  const PlainCsv csv =
      read_plain_csv(root_ / "results" / "icp-recognition" / "ci-outside" / "trials.csv");
  int failed = 0, outside = 0;
  for (const auto& cells : csv.rows) {
    failed += cells[csv.column("status")] == "too_few_points";
    outside += cells[csv.column("target")] == "outside";
  }
  EXPECT_EQ(failed, 3);
  EXPECT_EQ(outside, 5 * 3 * 4);  // the other views x initial poses x models
}

TEST_F(External, ScoreRefusesPosesOfTheWrongCountOrNotRigid) {
  const fs::path b = bundle("icp-recognition", "original");
  const std::string unit = "object=mug+orientation_deg=90";
  auto copy = [&](const std::string& name) {
    return copy_of(b / "predictions" / "original", name);
  };
  const fs::path short_file = copy("short");
  std::string text = slurp(short_file / unit / "poses.csv");
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  write_text(short_file / unit / "poses.csv", text);
  expect_refused(score("icp-recognition", b, short_file),
                 (short_file / unit / "poses.csv").string() +
                     ": 11 rows, expected 12 (one per row of starts.csv)");
  const fs::path scaled = copy("scaled");
  text = slurp(scaled / unit / "poses.csv");
  const std::size_t line2 = text.find('\n') + 1;
  write_text(scaled / unit / "poses.csv", text.substr(0, line2) +
                                              "0.001,2,0,0,0,0,1,0,0,0,0,1,0\n" +
                                              text.substr(text.find('\n', line2) + 1));
  expect_refused(score("icp-recognition", b, scaled),
                 (scaled / unit / "poses.csv").string() +
                     ": line 2: m00..m22 is not a rotation (|R^T R - I| = 3, det 2)");
  expect_refused(score("icp-recognition", b, b / "predictions" / "original", "weighted"),
                 "--method weighted: a target of icp-recognition has that name");
}

TEST_F(External, ShapeContextBuiltInModelScoredAsAnOutsideMethodGivesItsRowsExactly) {
  const fs::path b = bundle("shape-context", "SCSVM");
  const CliResult r = score("shape-context", b, b / "predictions" / "SCSVM", "sc_outside");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path run = root_ / "results" / "shape-context" / "ci-sc_outside";
  // Classification on the test patches, and the repeatability and robustness of the best
  // points, which come from the exported maps of every repeatability image under every mask.
  expect_same_rows(run / "trials.csv", "model", {"training_set"},
                   {"status", "test_patches", "test_positives", "auc", "best_accuracy",
                    "best_threshold", "majority_accuracy", "best_balanced_accuracy", "repeat_h",
                    "repeat_h_trained", "repeat_h_untrained", "repeat_points", "repeat_h_per_point",
                    "robust_1", "robust_2", "robust_3"},
                   "SCSVM", "sc_outside");
  EXPECT_NE(slurp(run / "tables" / "auc.csv").find("sc_outside"), std::string::npos);
}

TEST_F(External, ShapeContextExportsImagesMasksAndTrainingLabelsButNoTestLabels) {
  const std::vector<std::string> small{"--set", "training_sets=[pencils]",
                                       "--set", "images.test_per_class=2",
                                       "--set", "repeat.images_per_class=1"};
  const fs::path b = bundle("shape-context", "OrigLog", small);
  const nlohmann::json m = nlohmann::json::parse(slurp(b / "bundle.json"));
  ASSERT_EQ(m.at("units").size(), 1u);
  const fs::path dir = b / "units" / "training_set=pencils";
  std::set<std::string> files;
  for (const auto& f : m.at("units")[0].at("files")) files.insert(f.at("path"));
  for (const auto& f : files) {
    // Training images carry their grasp regions (and train/labels.csv the patch labels); test
    // images only the image and the object's mask.
    const bool grasp = f.find("grasp") != std::string::npos;
    if (f.rfind("train/", 0) == 0)
      EXPECT_TRUE(!grasp || f.substr(f.size() - 10) == "_grasp.png") << f;
    else
      EXPECT_FALSE(grasp) << f;
  }
  EXPECT_TRUE(files.count("grid.json") && files.count("train/labels.csv") &&
              files.count("test/patches.csv"));
  EXPECT_EQ(slurp(dir / "grid.json"), "{\"patch_px\": 10}\n");
  // Every patch of every test image is listed (64 x 48 of 10 px in 640 x 480), with no label.
  const PlainCsv test = read_plain_csv(dir / "test" / "patches.csv");
  EXPECT_EQ(test.header, (std::vector<std::string>{"image", "w", "v"}));
  std::map<std::string, int> per_image;
  for (const auto& row : test.rows) ++per_image[row[0]];
  EXPECT_EQ(per_image.size(), 2u);  // pencils: one class, 2 test images
  for (const auto& [image, n] : per_image) {
    EXPECT_EQ(n, 64 * 48) << image;
    const RgbImage rgb = io::read_rgb_image(dir / "test" / (image + ".png"));
    const Mask mask = io::read_mask_image(dir / "test" / (image + "_mask.png"));
    EXPECT_EQ(rgb.width, 640);
    EXPECT_EQ(mask.height, 480);
    EXPECT_GT(std::count(mask.data.begin(), mask.data.end(), 1), 100) << image;
  }
  // The repeatability images are shared by every unit (8 classes x 1, each under 4 masks).
  const PlainCsv repeat = read_plain_csv(b / "shared" / "repeat" / "patches.csv");
  EXPECT_EQ(repeat.header, (std::vector<std::string>{"image", "mask", "w", "v"}));
  EXPECT_EQ(repeat.rows.size(), 8u * 4u * 64u * 48u);
  for (const auto& f : m.at("shared"))
    EXPECT_EQ(f.at("path").get<std::string>().find("grasp"), std::string::npos);

  // Refusals: a probability above 1, a missing repeatability file.
  const fs::path p = copy_of(b / "predictions" / "OrigLog", "above");
  std::string text = slurp(p / "training_set=pencils" / "test.csv");
  write_text(p / "training_set=pencils" / "test.csv",
             "p_grasp\n1.25\n" + text.substr(text.find('\n', text.find('\n') + 1) + 1));
  expect_refused(score("shape-context", b, p, "outside", small),
                 (p / "training_set=pencils" / "test.csv").string() +
                     ": line 2: p_grasp 1.25 is outside [0, 1]");
  const fs::path no_repeat = copy_of(b / "predictions" / "OrigLog", "no_repeat");
  fs::remove(no_repeat / "training_set=pencils" / "repeat.csv");
  expect_refused(score("shape-context", b, no_repeat, "outside", small),
                 (no_repeat / "training_set=pencils" / "repeat.csv").string() + ": missing");
  expect_refused(score("shape-context", b, p, "SCSVM", small),
                 "--method SCSVM: a model of shape-context has that name");
}

TEST_F(External, SegmentEntropyBuiltInRepairsScoredAsAnOutsideMethodGiveTheirRowsExactly) {
  const fs::path b = bundle("segment-entropy", "clicks", {"--predictions-of", "none"});
  for (const std::string method : {"clicks", "none"}) {
    const CliResult r =
        score("segment-entropy", b, b / "predictions" / method, method + "_outside");
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_rows(
        root_ / "results" / "segment-entropy" / ("ci-" + method + "_outside") / "trials.csv",
        "method", {"source", "scene"},
        {"status", "object_points", "hypotheses_before", "incorrect_before", "labelled_right",
         "hypotheses", "correct_hypotheses", "incorrect_hypotheses"},
        method, method + "_outside");
    // Paired against every built-in repair.
    const std::string paired =
        slurp(root_ / "results" / "segment-entropy" / ("ci-" + method + "_outside") / "tables" /
              "repair_paired.csv");
    EXPECT_NE(paired.find("synthetic," + method + "_outside,dialog,8,"), std::string::npos)
        << paired;
  }
  // What a segmentation may start from: the points, their colours, which are above the table and
  // the built-in clusters; no object label.
  const nlohmann::json m = nlohmann::json::parse(slurp(b / "bundle.json"));
  ASSERT_EQ(m.at("units").size(), 8u);
  for (const auto& unit : m.at("units")) {
    const fs::path dir = b / "units" / unit.at("id").get<std::string>();
    EXPECT_EQ(header_of(dir / "points.csv"), "u,v,x_m,y_m,z_m,r,g,b,above,cluster");
    EXPECT_NE(slurp(dir / "scene.json").find("\"width\": 160"), std::string::npos);
  }
  const std::string unit = m.at("units")[2].at("id");
  fs::remove_all(root_ / "results");  // the runs above; a refusal must write nothing
  const fs::path half = copy_of(b / "predictions" / "none", "half");
  std::string text = slurp(half / unit / "segments.csv");
  const std::size_t line2 = text.find('\n') + 1;
  write_text(half / unit / "segments.csv",
             text.substr(0, line2) + "0.5\n" + text.substr(text.find('\n', line2) + 1));
  expect_refused(
      score("segment-entropy", b, half),
      (half / unit / "segments.csv").string() + ": line 2: segment 0.500000 is not an integer");
  expect_refused(score("segment-entropy", b, b / "predictions" / "none", "dialog"),
                 "--method dialog: a repair method of segment-entropy has that name");
}

TEST_F(External, TheExportedFilesHoldWhatAMethodMaySeeAndNoGroundTruth) {
  const fs::path ex = bundle("example", "gp");
  const nlohmann::json m = nlohmann::json::parse(slurp(ex / "bundle.json"));
  ASSERT_EQ(m.at("units").size(), 8u);
  for (const auto& unit : m.at("units")) {
    const fs::path dir = ex / "units" / unit.at("id").get<std::string>();
    std::vector<std::string> files;
    for (const auto& f : unit.at("files")) files.push_back(f.at("path"));
    EXPECT_EQ(files, (std::vector<std::string>{"observed.csv", "query.csv"}));
    EXPECT_EQ(header_of(dir / "observed.csv"), "x_m,height_m");
    EXPECT_EQ(header_of(dir / "query.csv"), "x_m");
    for (const auto& f : unit.at("files"))
      EXPECT_EQ(f.at("bytes").get<std::size_t>(),
                fs::file_size(dir / f.at("path").get<std::string>()));
  }

  const fs::path oc = bundle("occupancy-kernels", "SE");
  const nlohmann::json mo = nlohmann::json::parse(slurp(oc / "bundle.json"));
  ASSERT_EQ(mo.at("units").size(), 4u * 2u);  // 4 scenes x 2 free-sample counts
  for (const auto& unit : mo.at("units")) {
    const fs::path dir = oc / "units" / unit.at("id").get<std::string>();
    std::vector<std::string> files;
    for (const auto& f : unit.at("files")) files.push_back(f.at("path"));
    EXPECT_EQ(files, (std::vector<std::string>{"cells.csv", "grid.json", "training.csv"}));
    EXPECT_EQ(header_of(dir / "cells.csv"), "w,v,observed,p_sensor");
    EXPECT_EQ(header_of(dir / "training.csv"), "w,v,label");
    EXPECT_EQ(slurp(dir / "grid.json"), "{\"cols\": 40, \"rows\": 40}\n");
    // An unobserved cell carries no evidence: its p_sensor is the prior 0.5, for every one.
    std::istringstream in(slurp(dir / "cells.csv"));
    std::string line;
    std::getline(in, line);
    int unobserved = 0;
    while (std::getline(in, line)) {
      std::vector<std::string> c;
      std::stringstream s(line);
      for (std::string x; std::getline(s, x, ',');) c.push_back(x);
      ASSERT_EQ(c.size(), 4u);
      if (c[2] != "0") continue;
      EXPECT_EQ(c[3], "0.5") << line;
      ++unobserved;
    }
    EXPECT_GT(unobserved, 0);
  }
}

TEST_F(External, ScoreRefusesABundleOfAnotherConfig) {
  const fs::path b = bundle("example", "gp", {"--set", "seed=8"});
  expect_refused(score("example", b, b / "predictions" / "gp"),
                 (b / "bundle.json").string() +
                     ": a bundle of another config (study example, config " +
                     config_of("example").string() +
                     "): export this config, with the same --set values, and predict from that");
}

TEST_F(External, ScoreRefusesMissingMisSizedNonFiniteAndExtraPredictions) {
  const fs::path b = bundle("example", "gp");
  const fs::path good = b / "predictions" / "gp";
  const std::string unit = "scene=1+camera_height_m=0.6";
  auto copy = [&](const std::string& name) { return copy_of(good, name); };
  const fs::path missing = copy("missing");
  fs::remove_all(missing / unit);
  expect_refused(score("example", b, missing),
                 (missing / unit).string() + ": missing (the predictions of unit " + unit + ")");

  const fs::path short_file = copy("short");
  std::string text = slurp(short_file / unit / "prediction.csv");
  text.erase(text.rfind('\n', text.size() - 2) + 1);  // drop the last value
  write_text(short_file / unit / "prediction.csv", text);
  expect_refused(score("example", b, short_file), (short_file / unit / "prediction.csv").string() +
                                                      ": 59 rows, expected 60 (one per query row)");

  const fs::path nan = copy("nan");
  text = slurp(nan / unit / "prediction.csv");
  text.replace(text.find('\n') + 1, text.find('\n', text.find('\n') + 1) - text.find('\n') - 1,
               "nan");
  write_text(nan / unit / "prediction.csv", text);
  expect_refused(score("example", b, nan),
                 (nan / unit / "prediction.csv").string() + ": line 2: height_m nan is not finite");

  const fs::path header = copy("header");
  text = slurp(header / unit / "prediction.csv");
  write_text(header / unit / "prediction.csv", "height\n" + text.substr(text.find('\n') + 1));
  expect_refused(score("example", b, header),
                 (header / unit / "prediction.csv").string() +
                     ": line 1: the header is 'height', expected 'height_m'");

  const fs::path extra = copy("extra");
  write_text(extra / unit / "notes.txt", "hello\n");
  expect_refused(
      score("example", b, extra),
      (extra / unit / "notes.txt").string() +
          ": not a prediction file of example (each unit's folder holds prediction.csv)");
}

TEST_F(External, ScoreRefusesProbabilitiesOutsideZeroOneAndBadMethodNames) {
  const fs::path b = bundle("occupancy-kernels", "SE");
  const fs::path p = copy_of(b / "predictions" / "SE", "above");
  const std::string unit = "scene=2+n_free=200";
  std::string text = slurp(p / unit / "p_occupied.csv");
  write_text(p / unit / "p_occupied.csv",
             "p_occupied\n1.5\n" + text.substr(text.find('\n', text.find('\n') + 1) + 1));
  expect_refused(
      score("occupancy-kernels", b, p),
      (p / unit / "p_occupied.csv").string() + ": line 2: p_occupied 1.5 is outside [0, 1]");
  expect_refused(score("occupancy-kernels", b, b / "predictions" / "SE", "SE"),
                 "--method SE: a kernel of occupancy-kernels has that name");
  expect_refused(score("occupancy-kernels", b, b / "predictions" / "SE", "my method"),
                 "--method 'my method': must be a plain name (letters, digits, '.', '-', '_')");
  expect_refused(
      score("occupancy-kernels", root_ / "nowhere", b / "predictions" / "SE"),
      (root_ / "nowhere").string() + ": not a bundle (no bundle.json; tabletop export writes one)");
}

// haptic-exploration's methods act on what they found: an outside method is an agent, asked
// for each plan by each trial (harness/agent_process.hpp, haptic_exploration/agent.hpp).
class HapticAgent : public External {
 protected:
  CliResult score_agent(const std::string& agent, const std::string& method,
                        const std::string& study = "haptic-exploration") {
    return tabletop({"score", config_of(study).string(), "--agent", agent, "--method", method,
                     "--agent-timeout", "20", "--out", (root_ / "results").string(), "-q"});
  }
  // `tabletop agent`: the built-in strategy behind the protocol.
  static std::string builtin_agent(const std::string& strategy) {
    return shell_quote(TABLETOP_BINARY) + " agent " +
           shell_quote(config_of("haptic-exploration").string()) + " --method " + strategy;
  }
  // An agent in sh: the right hello, then `answer` to every plan (or, with `reply`, that shell
  // command instead of printing it).
  static std::string sh_agent(const std::string& answer, const std::string& reply = "") {
    return "while read -r l; do case \"$l\" in *'\"type\":\"hello\"'*) echo "
           "'{\"protocol\":\"tabletop-agent-1\",\"ready\":true}';; *'\"type\":\"plan\"'*) " +
           (reply.empty() ? "echo '" + answer + "'" : reply) + ";; esac; done";
  }
};

TEST_F(HapticAgent, BuiltInStrategiesAsAgentsGiveTheirRowsExactly) {
  for (const std::string strategy : {"stc", "prm_u3"}) {
    const CliResult r = score_agent(builtin_agent(strategy), strategy + "_agent");
    ASSERT_EQ(r.status, 0) << r.err;
    const fs::path run = root_ / "results" / "haptic-exploration" / ("ci-" + strategy + "_agent");
    expect_same_rows(
        run / "trials.csv", "strategy", {"scene", "model", "kernel"},
        {"status", "steps", "stop", "path_length", "replans", "contacts", "false_alarms", "plans",
         "auc_all_final", "auc_unknown_final", "variance_final", "auc_area_all", "auc_area_unknown",
         "gp_points", "newton_per_update"},
        strategy, strategy + "_agent");
    // One more strategy in the study's tables and paired tests.
    EXPECT_NE(slurp(run / "tables" / "auc_area.csv").find(strategy + "_agent"), std::string::npos);
    EXPECT_NE(slurp(run / "tables" / "paired.csv").find(strategy + "_agent"), std::string::npos);
    EXPECT_NE(slurp(run / "manifest.json").find("agent "), std::string::npos);
  }
}

TEST_F(HapticAgent, AnAgentThatDoesNotSpeakTheProtocolIsRefusedBeforeAnyTrial) {
  expect_refused(score_agent("true", "a"),
                 "--agent 'true': stopped before answering the hello (it exited, or closed its "
                 "input or output)");
  expect_refused(score_agent("echo nonsense", "a"),
                 "--agent 'echo nonsense': its answer to the hello is not JSON: 'nonsense'");
  expect_refused(score_agent("cat", "a"),
                 "--agent 'cat': its answer to the hello is not {\"protocol\": "
                 "\"tabletop-agent-1\", \"ready\": true}: "
                 "'{\"protocol\":\"tabletop-agent-1\",\"study\":\"haptic-exploration\",\"type\":"
                 "\"hello\"}'");
  expect_refused(tabletop({"score", config_of("haptic-exploration").string(), "--method", "a",
                           "--out", (root_ / "results").string(), "-q"}),
                 "score: pass --bundle and --predictions (predictions from files) or --agent (a "
                 "study whose methods act)");
  expect_refused(score_agent(builtin_agent("stc"), "stc"),
                 "--method stc: a strategy of haptic-exploration has that name");
  expect_refused(score_agent("cat", "a", "occupancy-kernels"),
                 "--agent: occupancy-kernels's methods do not act; export a bundle and score "
                 "predictions with --bundle and --predictions (docs/external-methods.md)");
  const CliResult files = tabletop({"score", config_of("haptic-exploration").string(), "--bundle",
                                    root_.string(), "--predictions", root_.string(), "--method",
                                    "a", "--out", (root_ / "results").string(), "-q"});
  expect_refused(files,
                 "--predictions: haptic-exploration's methods act on what they found, so they "
                 "cannot be scored from files; score an agent with --agent CMD "
                 "(docs/external-methods.md)");
}

TEST_F(HapticAgent, APlanThatLeavesTheGridJumpsOrIsNotJsonFailsItsTrialWithTheReason) {
  // The trials of a run, read by tabletop's own CSV reader (the errors hold quotes and commas).
  const auto trials = [&](const std::string& run) {
    const fs::path f = root_ / "results" / "haptic-exploration" / run / "trials.csv";
    return Table::from_csv(slurp(f), f.string());
  };
  struct Case {
    std::string answer, error;  // the error of every trial of the agent
  };
  for (const Case& c :
       {Case{"{\"path\":[100000]}",
             "agent: plan 0 (step 0): path[0] = 100000 is not a cell of "
             "the 30 x 30 grid (0 to 899)"},
        Case{"{\"path\":[0, 1]}", "is not a 4-neighbour of"},
        Case{"{\"paths\":[]}", "agent: plan 0 (step 0): its answer has no \"path\" list"},
        Case{"{\"path\":[],\"stop\":\"Done!\"}",
             "agent: plan 0 (step 0): \"stop\" = \"Done!\" is not a plain word (a-z, 0-9, _)"},
        Case{"oops", "agent: plan 0 (step 0): its answer is not JSON: 'oops'"}}) {
    fs::remove_all(root_ / "results");
    const CliResult r = score_agent(sh_agent(c.answer), "bad");
    ASSERT_EQ(r.status, 0) << r.err;  // the run is written: its trials record the failure
    const Table t = trials("ci-bad");
    int failed = 0;
    for (std::size_t row = 0; row < t.size(); ++row) {
      if (t.text(row, "strategy") != "bad") {
        EXPECT_EQ(t.text(row, "status"), "ok");
        continue;
      }
      EXPECT_EQ(t.text(row, "status"), "error");
      EXPECT_NE(t.text(row, "error").find(c.error), std::string::npos) << t.text(row, "error");
      ++failed;
    }
    EXPECT_EQ(failed, 4) << c.answer;  // 2 scenes x (og, gp/SE)
  }
  // An agent that does not answer in time fails its trials.
  fs::remove_all(root_ / "results");
  const std::string silent = sh_agent("", "sleep 3");
  ASSERT_EQ(tabletop({"score", config_of("haptic-exploration").string(), "--agent", silent,
                      "--method", "slow", "--agent-timeout", "0.5", "--out",
                      (root_ / "results").string(), "-q", "--set", "scenes=1"})
                .status,
            0);
  const Table slow = trials("ci-slow");
  int timed_out = 0;
  for (std::size_t row = 0; row < slow.size(); ++row) {
    if (slow.text(row, "strategy") != "slow") continue;
    EXPECT_EQ(slow.text(row, "error"),
              "agent: no answer to plan 0 (step 0) within 0.5 s (--agent-timeout; an agent must "
              "flush each answer line)");
    ++timed_out;
  }
  EXPECT_EQ(timed_out, 2);  // 1 scene x (og, gp/SE)
  // An empty plan with a plain word ends the episode with that word as its stop.
  fs::remove_all(root_ / "results");
  ASSERT_EQ(score_agent(sh_agent("{\"path\":[],\"stop\":\"done\"}"), "idle").status, 0);
  const Table t = trials("ci-idle");
  int idle = 0;
  for (std::size_t row = 0; row < t.size(); ++row) {
    if (t.text(row, "strategy") != "idle") continue;
    EXPECT_EQ(t.text(row, "stop"), "done");
    EXPECT_EQ(t.text(row, "steps"), "0");
    ++idle;
  }
  EXPECT_EQ(idle, 4);
}

TEST_F(External, AStudyThatCannotBeExportedSaysSo) {
  const CliResult r = tabletop(
      {"export", config_of("haptic-exploration").string(), "--out", (root_ / "b").string(), "-q"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "tabletop: error: " + config_of("haptic-exploration").string() +
                       ": haptic-exploration's methods act on what they found: nothing to "
                       "export; score an agent with `tabletop score CONFIG --agent CMD` "
                       "(docs/external-methods.md)\n");
  EXPECT_FALSE(fs::exists(root_ / "b"));
  const CliResult bad = tabletop({"export", config_of("example").string(), "--out",
                                  (root_ / "b").string(), "--predictions-of", "spline", "-q"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err,
            "tabletop: error: --predictions-of spline: not a method of the example study\n");
  EXPECT_FALSE(fs::exists(root_ / "b"));
}

}  // namespace
}  // namespace tabletop::testing
