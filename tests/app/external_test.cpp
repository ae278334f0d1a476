// `tabletop export` and `tabletop score`: a built-in method's exported predictions scored as an
// outside method reproduce its rows exactly; the exported files hold what a method may see and
// nothing else; and every refusal of score is one line naming the file, exit 2, nothing written.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../cli_util.hpp"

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
                  const std::string& method = "outside") {
    return tabletop({"score", config_of(study).string(), "--bundle", bundle.string(),
                     "--predictions", predictions.string(), "--method", method, "--out",
                     (root_ / "results").string(), "-q"});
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

// The header line of a CSV.
std::string header_of(const fs::path& csv) {
  const std::string text = slurp(csv);
  return text.substr(0, text.find('\n'));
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
  auto copy = [&](const std::string& name) {
    const fs::path p = root_ / name;
    fs::copy(good, p, fs::copy_options::recursive);
    return p;
  };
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
  const fs::path p = root_ / "above";
  fs::copy(b / "predictions" / "SE", p, fs::copy_options::recursive);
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

TEST_F(External, AStudyThatCannotBeExportedYetSaysSo) {
  const CliResult r = tabletop(
      {"export", config_of("shape-completion").string(), "--out", (root_ / "b").string(), "-q"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "tabletop: error: " + config_of("shape-completion").string() +
                       ": shape-completion cannot be exported (with this source) yet; see "
                       "docs/external-methods.md\n");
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
