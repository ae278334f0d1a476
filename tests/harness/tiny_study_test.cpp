// The harness on its own: a tiny study written the way every study is (typed options, a trial
// grid, rows by column name, an aggregation by group-by) runs through run_config into a complete
// run directory, its report is re-derived from the trial tables alone, and bad configs are
// refused before anything is written. This program links tabletop::harness (and core) only:
// none of PCL, CGAL, OpenCV or libsvm.
#include <gtest/gtest.h>

#include <optional>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/core/table_ops.hpp"
#include "tabletop/harness/registry.hpp"
#include "tabletop/harness/runner.hpp"
#include "tabletop/harness/typed_study.hpp"

namespace tabletop::harness {
namespace {

namespace fs = std::filesystem;

// The mean of n uniform draws, estimated by two methods: the sample mean and the midrange.
struct TinyOptions {
  int scenes = 3;
  std::vector<std::int64_t> draws{10, 100};
  std::vector<std::string> methods{"mean", "midrange"};
  bool fail = false;        // every trial throws (a run none of whose trials succeeds)
  std::string fail_method;  // this method's rows fail in every trial (the others succeed)
};

const OptionSchema<TinyOptions>& tiny_options() {
  static const OptionSchema<TinyOptions> s = [] {
    OptionSchema<TinyOptions> s;
    s.add("scenes", {1, 1000}, "Repetitions.", &TinyOptions::scenes);
    s.add("draws", {1, 100000}, "Draws per repetition.", &TinyOptions::draws);
    s.add_choice("methods", {"mean", "midrange"}, "Estimators.", &TinyOptions::methods);
    s.add("fail", "Every trial throws.", &TinyOptions::fail);
    s.add("fail_method", "This method fails in every trial.", &TinyOptions::fail_method);
    return s;
  }();
  return s;
}

class TinyPlan final : public GridPlan {
 public:
  TinyPlan(const TinyOptions& o, std::uint64_t seed)
      : GridPlan(TrialGrid()
                     .add_count("scene", static_cast<std::size_t>(o.scenes))
                     .add("draws", o.draws),
                 {.inner_keys = {"method"}, .results = {"estimate", "abs_error"}}),
        o_(o),
        seed_(seed) {}
  // A made-up estimate for the harness's check: 10 MB per draw of the largest setting.
  std::optional<MemoryEstimate> memory_estimate() const override {
    const auto most = *std::max_element(o_.draws.begin(), o_.draws.end());
    return MemoryEstimate{1e7 * static_cast<double>(most), "draws", "10 MB per draw"};
  }
  TrialOutput run_trial(std::size_t i) const override {
    const auto [scene, draws] = grid().split<2>(i);
    if (o_.fail) throw std::runtime_error("scene " + std::to_string(scene) + " has no table");
    Rng rng = Rng::derive(seed_, "tiny/scene", scene);
    std::vector<double> x(static_cast<std::size_t>(o_.draws[draws]));
    for (auto& v : x) v = rng.uniform();
    TrialOutput out;
    for (const auto& m : o_.methods) {
      double est = 0;
      if (m == "mean") {
        for (double v : x) est += v / static_cast<double>(x.size());
      } else {
        est = 0.5 * (*std::min_element(x.begin(), x.end()) + *std::max_element(x.begin(), x.end()));
      }
      Row r = row();
      r["method"] = m;
      r["estimate"] = est;
      r["abs_error"] = std::abs(est - 0.5);
      if (m == o_.fail_method) r["estimate"] = r["abs_error"] = Cell{};
      out.rows.push_back(r.cells());
      out.row_status.emplace_back(m == o_.fail_method ? "error" : "ok",
                                  m == o_.fail_method ? "no estimate" : "");
    }
    return out;
  }

 private:
  TinyOptions o_;
  std::uint64_t seed_;
};

Aggregation tiny_aggregate(const TinyOptions&, const TrialTables& t) {
  Aggregation agg;
  agg.tables.push_back({"summary", "Absolute error per method and number of draws",
                        summarise_long(t.trials, {"method", "draws"}, {"abs_error"})});
  agg.figures.push_back({"errors", "Errors.",
                         R"({"kind": "box", "table": "trials.csv", "value": "abs_error",
                             "group": "method"})"});
  return agg;
}

const Registry& tiny_registry() {
  static const Registry r = [] {
    Registry r;
    r.add(make_study<TinyOptions>(
        {.name = "tiny",
         .title = "Estimators of the mean of uniform draws",
         .options = &tiny_options,
         .check =
             [](const TinyOptions& o, const Params& p) {
               for (auto d : o.draws)
                 if (d < 2 &&
                     std::find(o.methods.begin(), o.methods.end(), "midrange") != o.methods.end())
                   p.fail("draws", std::to_string(d) + " draw: the midrange needs two");
             },
         .plan = [](const TinyOptions& o, const Params&, const RunEnv& env)
             -> std::unique_ptr<StudyPlan> { return std::make_unique<TinyPlan>(o, env.seed); },
         .aggregate = &tiny_aggregate,
         .labels = []() -> const Labels& {
           static const Labels l = {{"summary", "Error per estimator"},
                                    {"abs_error", "absolute error"},
                                    {"midrange", "midrange of the draws"}};
           return l;
         }}));
    r.on_run([](Manifest& m) { m.notes.emplace_back("tiny", "prepared"); });
    return r;
  }();
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("tabletop_tiny_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  // No figures in a hermetic test: a Python without matplotlib.
  ::setenv("TABLETOP_PYTHON", "/bin/false", 1);
  return dir;
}

fs::path write_config(const fs::path& dir, const std::string& text) {
  const fs::path cfg = dir / "tiny.yaml";
  std::ofstream(cfg) << text;
  return cfg;
}

// A quiet request to run `yaml` (written as dir/tiny.yaml) into `out`.
RunRequest tiny_request(const fs::path& dir, const std::string& yaml, const fs::path& out) {
  RunRequest req;
  req.config = write_config(dir, yaml);
  req.out_dir = out;
  req.quiet = true;
  return req;
}

TEST(TinyStudy, RunsIntoACompleteRunDirectory) {
  const fs::path dir = fresh("run");
  RunRequest req;
  req.config = write_config(dir, "study: tiny\nseed: 3\nscenes: 2\n");
  req.out_dir = dir / "results";
  req.jobs = 2;
  req.quiet = true;
  const fs::path run = run_config(tiny_registry(), req);
  EXPECT_EQ(run, dir / "results/tiny/tiny");
  for (const char* f : {"config.resolved.yaml", "manifest.json", "trials.csv", "tables/summary.csv",
                        "tables/summary.md", "figures.json", "report.md", "log.txt"})
    EXPECT_TRUE(fs::exists(run / f)) << f;
  const Table t = Table::from_csv(slurp(run / "trials.csv"), "trials.csv");
  ASSERT_EQ(t.size(), 2u * 2u * 2u);  // scenes x draws x methods
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"trial", "scene", "draws", "method", "status",
                                                   "error", "estimate", "abs_error"}));
  EXPECT_EQ(t.text(3, "draws"), "100");
  EXPECT_EQ(t.text(3, "method"), "midrange");
  // The sample mean of 100 uniform draws is within 4 standard errors (0.029) of 1/2.
  EXPECT_LT(*t.number(2, "abs_error"), 4 * std::sqrt(1.0 / 12 / 100));
  const Table s = Table::from_csv(slurp(run / "tables/summary.csv"), "summary.csv");
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s.text(0, "method") + "/" + s.text(0, "draws") + "/" + s.text(0, "n"), "mean/10/2");
  EXPECT_NE(slurp(run / "manifest.json").find("\"tiny\": \"prepared\""), std::string::npos);
  EXPECT_NE(slurp(run / "report.md").find("Figures were not made"), std::string::npos);
  EXPECT_NE(slurp(run / "config.resolved.yaml").find("draws: [10, 100]"), std::string::npos);
}

TEST(Labels, GenericReadingOfMachineNames) {
  EXPECT_EQ(generic_label("yaw_deg"), "yaw [deg]");
  EXPECT_EQ(generic_label("smse_pred_truth_all"), "SMSE pred truth all");
  EXPECT_EQ(generic_label("mse_mm2"), "MSE [mm²]");
  EXPECT_EQ(generic_label("ci95_low"), "95% CI low");
  EXPECT_EQ(generic_label("_deg"), "deg");  // a suffix alone is not a unit
  EXPECT_EQ(generic_label("mugs_cups"), "mugs cups");
  EXPECT_EQ(label({{"mugs_cups", "mugs and cups"}}, "mugs_cups"), "mugs and cups");
  EXPECT_EQ(label({}, "auc"), "AUC");
  // A table named like a value: its heading from "table:<name>", the value keeps its label.
  const Labels both{{"table:auc", "AUC per training set and model"}, {"auc", "AUC"}};
  EXPECT_EQ(heading(both, "auc"), "AUC per training set and model");
  EXPECT_EQ(label(both, "auc"), "AUC");
  EXPECT_EQ(heading({{"auc", "AUC"}}, "auc"), "AUC");
  EXPECT_EQ(heading({}, "smse_all"), "SMSE all");
}

// What a person reads is labelled from the study's label table; the CSVs keep machine names.
TEST(TinyStudy, ReportHeadingsHeadersAndFigureLabelsComeFromTheLabelTable) {
  const fs::path dir = fresh("labels");
  const fs::path run =
      run_config(tiny_registry(), tiny_request(dir, "study: tiny\nscenes: 2\n", dir / "results"));
  const std::string report = slurp(run / "report.md");
  EXPECT_NE(report.find("## Error per estimator\n"), std::string::npos) << report;
  EXPECT_EQ(report.find("## summary"), std::string::npos);
  EXPECT_NE(report.find("| method | draws | metric | n | mean | std | 95% CI low | 95% CI high |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("| midrange of the draws | 10 | absolute error | 2 |"), std::string::npos)
      << report;
  // Two scenes per group: the report says the intervals rest on few values.
  EXPECT_NE(report.find("n = 2 at the least"), std::string::npos) << report;
  const std::string csv = slurp(run / "tables/summary.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "method,draws,metric,n,mean,std,ci95_low,ci95_high,median");
  EXPECT_NE(csv.find("midrange,10,abs_error,2,"), std::string::npos) << csv;
  const std::string figures = slurp(run / "figures.json");
  EXPECT_NE(figures.find("\"abs_error\": \"absolute error\""), std::string::npos) << figures;
  EXPECT_NE(figures.find("\"ci95_low\": \"95% CI low\""), std::string::npos) << figures;
  EXPECT_NE(figures.find("\"midrange\": \"midrange of the draws\""), std::string::npos);
}

// A method that fails where the others of its trial succeed has its own status and error in
// trials.csv, and the tables leave its rows out.
TEST(TinyStudy, AMethodThatFailsHasItsOwnRowStatus) {
  const fs::path dir = fresh("row_status");
  const fs::path run = run_config(
      tiny_registry(),
      tiny_request(dir, "study: tiny\nscenes: 2\nfail_method: midrange\n", dir / "results"));
  const Table t = Table::from_csv(slurp(run / "trials.csv"), "trials.csv");
  for (std::size_t r = 0; r < t.size(); ++r) {
    const bool failed = t.text(r, "method") == "midrange";
    EXPECT_EQ(t.text(r, "status"), failed ? "error" : "ok");
    EXPECT_EQ(t.text(r, "error"), failed ? "no estimate" : "");
  }
  const Table s = Table::from_csv(slurp(run / "tables/summary.csv"), "summary.csv");
  for (std::size_t r = 0; r < s.size(); ++r) EXPECT_EQ(s.text(r, "method"), "mean");
  // The CSV row carries the method's own status and error.
  EXPECT_NE(slurp(run / "trials.csv").find(",midrange,error,no estimate,"), std::string::npos);
}

// A run none of whose trials succeeds keeps its run directory (the errors are in trials.csv)
// but is an error (exit status 2 through the CLI), not a success.
TEST(TinyStudy, ARunWhoseTrialsAllFailIsAnError) {
  const fs::path dir = fresh("all_fail");
  RunRequest req = tiny_request(dir, "study: tiny\nscenes: 2\nfail: true\n", dir / "results");
  try {
    run_config(tiny_registry(), req);
    FAIL() << "no error";
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("all 4 trials failed (trial 0: error: scene 0 has no table)"),
              std::string::npos)
        << what;
  }
  const Table t = Table::from_csv(slurp(dir / "results/tiny/tiny/trials.csv"), "trials.csv");
  EXPECT_EQ(t.size(), 4u);
  EXPECT_EQ(t.text(0, "status"), "error");
  // One failing trial among good ones is not an error of the run.
  req.config = write_config(dir, "study: tiny\nscenes: 2\n");
  req.force = true;
  EXPECT_NO_THROW(run_config(tiny_registry(), req));
}

// compare refuses tolerances that would make every comparison pass, and runs of two studies.
TEST(TinyStudy, CompareRefusesBadTolerancesAndRunsOfDifferentStudies) {
  const fs::path dir = fresh("compare");
  RunRequest req = tiny_request(dir, "study: tiny\nscenes: 2\n", dir / "results");
  const fs::path run = run_config(tiny_registry(), req);
  std::ostringstream out;
  EXPECT_EQ(compare_runs(run, run, {}, out), 0);
  EXPECT_THROW(compare_runs(run, run, {.rtol = NAN}, out), ConfigError);
  EXPECT_THROW(compare_runs(run, run, {.atol = -1e-9}, out), ConfigError);
  const fs::path other = dir / "other";
  fs::create_directories(other);
  fs::copy(run / "tables", other / "tables");
  std::ofstream(other / "manifest.json") << "{\"study\": \"height-maps\"}";
  try {
    compare_runs(run, other, {}, out);
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("is a run of tiny"), std::string::npos) << e.what();
  }
  fs::remove(other / "manifest.json");  // a reference holds only tables/: compared as before
  EXPECT_EQ(compare_runs(run, other, {}, out), 0);
}

// compare says where two runs were made differently (another OpenBLAS kernel, CPU or seed), and
// still compares their tables; runs made alike, or a reference without a manifest, get no note.
TEST(TinyStudy, CompareNotesWhatMadeTheRunsDifferently) {
  const fs::path dir = fresh("compare-making");
  RunRequest req = tiny_request(dir, "study: tiny\nscenes: 2\n", dir / "results");
  const fs::path run = run_config(tiny_registry(), req);
  const auto manifest = nlohmann::json::parse(slurp(run / "manifest.json"));
  ASSERT_TRUE(manifest["host"].contains("cpu"));
  ASSERT_TRUE(manifest["environment"].is_object());
  const char* note = "A and B were made differently";
  std::ostringstream same;
  EXPECT_EQ(compare_runs(run, run, {}, same), 0);
  EXPECT_EQ(same.str().find(note), std::string::npos) << same.str();

  const fs::path other = dir / "other";
  fs::create_directories(other);
  fs::copy(run / "tables", other / "tables");
  auto changed = manifest;
  changed["build"]["libraries"]["openblas"] = "OpenBLAS 0.3.21 Cooperlake";
  changed["build"]["libraries"]["eigen"] = "9.9.9";
  changed["host"]["cpu"] = "another CPU";
  changed["environment"]["OPENBLAS_CORETYPE"] = "Cooperlake";
  changed["host"]["name"] = "elsewhere";  // not a difference in what made the numbers
  changed["start_time"] = "2000-01-01T00:00:00Z";
  std::ofstream(other / "manifest.json") << changed.dump(2);
  std::string config = slurp(run / "config.resolved.yaml");
  ASSERT_NE(config.find("\nscenes: 2\n"), std::string::npos) << config;
  config.replace(config.find("\nscenes: 2\n"), 11, "\nscenes: 3\n");
  config.replace(config.find("\nseed: "), 7, "\nseed: 99");  // the manifest's seed says it
  std::ofstream(other / "config.resolved.yaml") << config;
  std::ostringstream differ;
  EXPECT_EQ(compare_runs(run, other, {}, differ), 0);  // the tables are the same
  const std::string text = differ.str();
  EXPECT_NE(text.find(note), std::string::npos) << text;
  // The tiny study records no OpenBLAS, so A's side of that line says so.
  ASSERT_FALSE(manifest["build"]["libraries"].contains("openblas"));
  EXPECT_NE(text.find("  build/libraries/openblas: (not recorded) | OpenBLAS 0.3.21 Cooperlake\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  build/libraries/eigen: " +
                      manifest["build"]["libraries"]["eigen"].get<std::string>() + " | 9.9.9\n"),
            std::string::npos)
      << text;
  EXPECT_NE(
      text.find("  host/cpu: " + manifest["host"]["cpu"].get<std::string>() + " | another CPU\n"),
      std::string::npos)
      << text;
  const std::string env_a = manifest["environment"].contains("OPENBLAS_CORETYPE")
                                ? manifest["environment"]["OPENBLAS_CORETYPE"].get<std::string>()
                                : "(not recorded)";
  if (env_a != "Cooperlake") {
    EXPECT_NE(text.find("  environment/OPENBLAS_CORETYPE: " + env_a + " | Cooperlake\n"),
              std::string::npos)
        << text;
  }
  EXPECT_NE(text.find("  config/scenes: 2 | 3\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("config/seed"), std::string::npos) << text;
  EXPECT_EQ(text.find("config/draws"), std::string::npos) << text;  // the same
  EXPECT_EQ(text.find("host/name"), std::string::npos) << text;
  EXPECT_EQ(text.find("start_time"), std::string::npos) << text;
  EXPECT_NE(text.find("SAME: 0"), std::string::npos) << text;

  // A damaged config is said in the note, and the tables are still compared.
  std::ofstream(other / "config.resolved.yaml") << "scenes: [unclosed\n";
  std::ostringstream damaged;
  EXPECT_EQ(compare_runs(run, other, {}, damaged), 0);
  EXPECT_NE(damaged.str().find("  config: (not recorded) | (unreadable: "), std::string::npos)
      << damaged.str();
  fs::remove(other / "config.resolved.yaml");

  // No variable set (an empty environment) and an older manifest without one say the same.
  const fs::path third = dir / "third";
  fs::create_directories(third);
  fs::copy(run / "tables", third / "tables");
  auto empty_env = manifest, no_env = manifest;
  empty_env["environment"] = nlohmann::json::object();
  no_env.erase("environment");
  std::ofstream(other / "manifest.json") << empty_env.dump(2);
  std::ofstream(third / "manifest.json") << no_env.dump(2);
  std::ostringstream empty;
  EXPECT_EQ(compare_runs(other, third, {}, empty), 0);
  EXPECT_EQ(empty.str().find(note), std::string::npos) << empty.str();

  fs::remove(other / "manifest.json");  // a reference: nothing to say about how it was made
  std::ostringstream reference;
  EXPECT_EQ(compare_runs(run, other, {}, reference), 0);
  EXPECT_EQ(reference.str().find(note), std::string::npos) << reference.str();
}

// A run whose estimate exceeds the machine's memory is refused on the driving key before
// anything is written, unless --no-memory-check; one within it logs the estimate.
TEST(TinyStudy, ARunEstimatedBeyondTheMachinesMemoryIsRefused) {
  const fs::path dir = fresh("memory");
  const double machine = machine_memory_bytes();
  ASSERT_GT(machine, 0);
  const auto draws = static_cast<long long>(4 * machine / 1e7);  // 4 machines' worth
  RunRequest req = tiny_request(
      dir, "study: tiny\nscenes: 1\ndraws: [10, " + std::to_string(draws) + "]\n", dir / "results");
  try {
    run_config(tiny_registry(), req);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(":3: draws: the estimated peak memory, "), std::string::npos) << what;
    EXPECT_NE(what.find(" per trial x 1 job(s) (10 MB per draw), exceeds this machine's "),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("; lower draws or --jobs, or pass --no-memory-check to run anyway"),
              std::string::npos)
        << what;
  }
  EXPECT_FALSE(fs::exists(dir / "results"));
  req.no_memory_check = true;  // the estimate is made up: the trials need almost nothing
  req.config = write_config(dir, "study: tiny\nscenes: 1\ndraws: [10, 20]\n");
  const fs::path run = run_config(tiny_registry(), req);
  EXPECT_NE(slurp(run / "log.txt").find("estimated peak memory 191 MiB per trial (10 MB per draw)"),
            std::string::npos);
}

// A config must be a regular file: a device would be read until memory runs out.
TEST(TinyStudy, AConfigThatIsNotARegularFileIsRefused) {
  try {
    read_config_study("/dev/zero");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/dev/zero: not a regular file (a config must be a YAML file)");
  }
  EXPECT_THROW(read_config_study("/nonexistent/x.yaml"), ConfigError);
}

TEST(TinyStudy, ReportRederivesTheTablesAndJobsDoNotMatter) {
  const fs::path dir = fresh("report");
  RunRequest req = tiny_request(dir, "study: tiny\nscenes: 4\n", dir / "a");
  const fs::path one = run_config(tiny_registry(), req);
  req.out_dir = dir / "b";
  req.jobs = 3;
  const fs::path three = run_config(tiny_registry(), req);
  EXPECT_EQ(slurp(one / "trials.csv"), slurp(three / "trials.csv"));
  const std::string summary = slurp(one / "tables/summary.csv");
  fs::remove(one / "tables/summary.csv");
  report_run(tiny_registry(), one, true);
  EXPECT_EQ(slurp(one / "tables/summary.csv"), summary);
}

TEST(TinyStudy, BadConfigsAreRefusedBeforeAnythingIsWritten) {
  const fs::path dir = fresh("bad");
  RunRequest req;
  req.out_dir = dir / "results";
  req.quiet = true;
  auto message = [&](const std::string& text) {
    req.config = write_config(dir, text);
    try {
      run_config(tiny_registry(), req);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string cfg = (dir / "tiny.yaml").string();
  EXPECT_EQ(message("study: tiny\nmethods: [median]\n"),
            cfg + ":2: methods: 'median' is not one of mean, midrange");
  EXPECT_EQ(message("study: tiny\ndraws: [1, 5]\n"),
            cfg + ":2: draws: 1 draw: the midrange needs two");
  EXPECT_EQ(message("study: huge\n"), cfg + ": study: 'huge' is not one of tiny");
  EXPECT_FALSE(fs::exists(dir / "results"));
}

TEST(TinyStudy, DescribeListsTheDeclaredKeys) {
  std::ostringstream out;
  describe_study(tiny_registry(), "tiny", out, false);
  EXPECT_NE(out.str().find("draws  (list of int, default [10, 100], [1, 100000])"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("seed  (int, default 1"), std::string::npos);
}

}  // namespace
}  // namespace tabletop::harness
