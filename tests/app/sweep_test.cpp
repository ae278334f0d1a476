// `tabletop run --sweep` and `tabletop summarize` on the example study: the sweep's run names and
// index are deterministic, each run is the config with its values, sharded sweeps merge to the
// same runs, bad sweeps are the usual one-line config errors, and the summary's numbers are the
// runs' own (recomputed here from trials.csv).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "../cli_util.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

const std::string kConfig =
    (fs::path(TABLETOP_SOURCE_DIR) / "experiments" / "example" / "ci.yaml").string();
const std::string kHeights = "camera_heights_m=[0.3],[0.3, 0.6]";

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = per_test_dir("sweep");
    env_ = without_figures(root_);
  }
  CliResult tabletop(std::vector<std::string> args) {
    return run_tabletop(args, root_ / "io", env_);
  }
  CliResult sweep(const std::string& out, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"run",     kConfig,  "--sweep", "seed=1,2",
                                  "--sweep", kHeights, "--out",   (root_ / out).string(),
                                  "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return tabletop(args);
  }
  // A refusal: exit 2, the one line, and nothing written under `out`.
  void expect_refused(const CliResult& r, const std::string& message, const std::string& out) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "tabletop: error: " + message + "\n");
    EXPECT_FALSE(fs::exists(root_ / out)) << "something was written";
  }
  fs::path root_;
  std::vector<std::string> env_;
};

const std::vector<std::string> kRuns{
    "seed=1+camera_heights_m=0.3", "seed=1+camera_heights_m=0.3_0.6", "seed=2+camera_heights_m=0.3",
    "seed=2+camera_heights_m=0.3_0.6"};

TEST_F(Sweep, RunsTheCartesianProductUnderDeterministicNames) {
  const CliResult r = sweep("a");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path dir = root_ / "a" / "example" / "ci-sweep";
  EXPECT_EQ(r.out, dir.string() + "\n");
  EXPECT_EQ(slurp(dir / "index.csv"),
            "run,seed,camera_heights_m\n"
            "seed=1+camera_heights_m=0.3,1,[0.3]\n"
            "seed=1+camera_heights_m=0.3_0.6,1,\"[0.3, 0.6]\"\n"
            "seed=2+camera_heights_m=0.3,2,[0.3]\n"
            "seed=2+camera_heights_m=0.3_0.6,2,\"[0.3, 0.6]\"\n");
  for (const std::string& run : kRuns) {
    const std::string yaml = slurp(dir / run / "config.resolved.yaml");
    EXPECT_NE(yaml.find(std::string("seed: ") + run[5]), std::string::npos) << run << yaml;
    const bool both = run.find("0.6") != std::string::npos;
    EXPECT_NE(yaml.find(both ? "camera_heights_m: [0.3, 0.6]" : "camera_heights_m: [0.3]"),
              std::string::npos)
        << run << yaml;
  }
  // The same sweep again, elsewhere: the same index and the same trials, run for run.
  ASSERT_EQ(sweep("b").status, 0);
  const fs::path other = root_ / "b" / "example" / "ci-sweep";
  EXPECT_EQ(slurp(other / "index.csv"), slurp(dir / "index.csv"));
  for (const std::string& run : kRuns)
    EXPECT_TRUE(slurp(other / run / "trials.csv") == slurp(dir / run / "trials.csv")) << run;
  // A run of the sweep equals the plain run of the config with its values set.
  const CliResult plain =
      tabletop({"run", kConfig, "--set", "seed=2", "--set", "camera_heights_m=[0.3]", "--out",
                (root_ / "plain").string(), "-q"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_TRUE(slurp(root_ / "plain" / "example" / "ci" / "trials.csv") ==
              slurp(dir / kRuns[2] / "trials.csv"));
}

TEST_F(Sweep, AnExistingSweepIsRefusedUnlessResumedOrForced) {
  ASSERT_EQ(sweep("a").status, 0);
  const CliResult again = sweep("a");
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("a run of this sweep exists; pass --resume"), std::string::npos)
      << again.err;
  const fs::path dir = root_ / "a" / "example" / "ci-sweep";
  fs::remove_all(dir / kRuns[3]);
  const CliResult resumed = sweep("a", {"--resume"});
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_TRUE(fs::exists(dir / kRuns[3] / "trials.csv"));
  EXPECT_EQ(sweep("a", {"--force"}).status, 0);
}

TEST_F(Sweep, BadSweepsAreTheUsualOneLineConfigErrors) {
  auto run = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> args{"run", kConfig, "--out", (root_ / "bad").string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    return tabletop(args);
  };
  expect_refused(run({"--sweep", "nope=1,2"}),
                 "--sweep: nope: unknown key (valid keys: study, seed, scenes, profile, "
                 "camera_heights_m, noise_m, methods) (in sweep run nope=1)",
                 "bad");
  expect_refused(run({"--sweep", "scenes=2,x"}),
                 "--sweep: scenes: 'x' is not an integer (in sweep run scenes=x)", "bad");
  expect_refused(run({"--sweep", "scenes=2,3", "--set", "scenes=4"}),
                 "--sweep scenes: also set by --set scenes=4", "bad");
  expect_refused(run({"--sweep", "scenes"}),
                 "--sweep 'scenes': must be key=v1,v2,... (e.g. seed=1,2,3)", "bad");
  expect_refused(run({"--sweep", "scenes=2,,3"}),
                 "--sweep 'scenes=2,,3': an empty value (values are separated by ',')", "bad");
  expect_refused(run({"--sweep", "scenes=2", "--sweep", "scenes=3"}),
                 "--sweep scenes: swept twice (give all its values in one --sweep)", "bad");
  expect_refused(run({"--sweep", "scenes=2,2"}), "--sweep scenes: '2' twice", "bad");
  // A key that does not apply under the config's other settings.
  const std::string occupancy =
      (fs::path(TABLETOP_SOURCE_DIR) / "experiments" / "occupancy-kernels" / "ci.yaml").string();
  const CliResult unused = tabletop(
      {"run", occupancy, "--sweep", "recorded.dir=a,b", "--out", (root_ / "bad").string(), "-q"});
  expect_refused(unused,
                 "--sweep: recorded.dir: is set but unused: it applies only when source is "
                 "'recorded', and source is 'synthetic' (in sweep run recorded.dir=a)",
                 "bad");
}

TEST_F(Sweep, ShardedSweepRunsMergeToTheUnshardedOnes) {
  ASSERT_EQ(sweep("whole").status, 0);
  for (const char* k : {"1/2", "2/2"}) {
    const CliResult r = sweep("sharded", {"--shard", k});
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const fs::path dir = root_ / "sharded" / "example" / "ci-sweep";
  for (const std::string& run : kRuns) {
    const CliResult m = tabletop({"merge", (dir / (run + ".shard-1-of-2")).string(),
                                  (dir / (run + ".shard-2-of-2")).string(), "-q"});
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_EQ(m.out, (dir / run).string() + "\n");  // beside its shards
    EXPECT_TRUE(slurp(dir / run / "trials.csv") ==
                slurp(root_ / "whole" / "example" / "ci-sweep" / run / "trials.csv"))
        << run;
  }
}

// The mean of `metric` per `method` over the ok rows of a trials.csv, read here independently.
std::map<std::string, std::pair<int, double>> means(const fs::path& trials,
                                                    const std::string& metric) {
  const PlainCsv csv = read_plain_csv(trials);
  std::map<std::string, std::pair<int, double>> out;
  for (const auto& cells : csv.rows) {
    if (cells[csv.column("status")] != "ok") continue;
    auto& [n, sum] = out[cells[csv.column("method")]];
    ++n;
    sum += std::stod(cells[csv.column(metric)]);
  }
  for (auto& [m, v] : out) v.second /= v.first;
  return out;
}

TEST_F(Sweep, SummarizeTabulatesEachRunsHeadlineMetricPerMethod) {
  ASSERT_EQ(sweep("a").status, 0);
  const CliResult single =
      tabletop({"run", kConfig, "--out", (root_ / "a").string(), "--name", "plain", "-q"});
  ASSERT_EQ(single.status, 0) << single.err;
  const fs::path sweep_dir = root_ / "a" / "example" / "ci-sweep";
  const fs::path plain = root_ / "a" / "example" / "plain";
  const fs::path out = root_ / "summary";
  const CliResult r =
      tabletop({"summarize", sweep_dir.string(), plain.string(), "--out", out.string(), "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, (out / "summary.md").string() + "\n");
  const std::string csv = slurp(out / "summary.csv");
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header,
            "study,metric,sweep,run,seed,camera_heights_m,method,n,mean,ci95_low,ci95_high");
  int rows = 0;
  for (std::string line; std::getline(lines, line); ++rows) {
    // study,metric,sweep,run,seed,heights (maybe quoted),method,n,mean,...
    const bool quoted = line.find('"') != std::string::npos;
    std::string rest = line;
    if (quoted) rest.erase(rest.find('"'), rest.rfind('"') - rest.find('"') + 1);
    std::vector<std::string> cells;
    std::stringstream s(rest);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 11u) << line;
    const fs::path dir = cells[2].empty() ? plain : sweep_dir / cells[3];
    const auto expected = means(dir / "trials.csv", "rmse_hidden_m");
    ASSERT_TRUE(expected.count(cells[6])) << line;
    EXPECT_EQ(std::stoi(cells[7]), expected.at(cells[6]).first) << line;
    EXPECT_NEAR(std::stod(cells[8]), expected.at(cells[6]).second, 1e-12) << line;
    EXPECT_LE(std::stod(cells[9]), std::stod(cells[8])) << line;
    EXPECT_GE(std::stod(cells[10]), std::stod(cells[8])) << line;
  }
  EXPECT_EQ(rows, 5 * 3);  // 5 runs x nearest, linear, gp
  EXPECT_NE(slurp(out / "figures.json").find("\"bar_ci\""), std::string::npos);
  EXPECT_NE(slurp(out / "summary.md").find("| example | rmse_hidden_m | ci-sweep |"),
            std::string::npos);
  // An existing summary is kept unless --force.
  const CliResult again = tabletop({"summarize", plain.string(), "--out", out.string(), "-q"});
  EXPECT_EQ(again.status, 2);
  EXPECT_EQ(tabletop({"summarize", plain.string(), "--out", out.string(), "--force", "-q"}).status,
            0);
}

TEST_F(Sweep, SummarizeTellsApartRunsOfTheSameName) {
  for (const char* out : {"one", "two"})
    ASSERT_EQ(tabletop({"run", kConfig, "--out", (root_ / out).string(), "-q"}).status, 0);
  const fs::path a = root_ / "one" / "example" / "ci", b = root_ / "two" / "example" / "ci";
  const CliResult r =
      tabletop({"summarize", a.string(), b.string(), "--out", (root_ / "summary").string(), "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const PlainCsv csv = read_plain_csv(root_ / "summary" / "summary.csv");
  std::set<std::string> runs;
  for (const auto& row : csv.rows) runs.insert(row[csv.column("run")]);
  EXPECT_EQ(runs, (std::set<std::string>{a.string(), b.string()}));
}

TEST_F(Sweep, SummarizeRefusesWhatIsNotARunOrASweep) {
  const fs::path nothing = root_ / "nothing";
  fs::create_directories(nothing);
  const CliResult r = tabletop({"summarize", nothing.string(), "--out", (root_ / "s").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "tabletop: error: " + nothing.string() +
                       ": neither a run directory (no manifest.json and trials.csv) nor a sweep "
                       "folder (no index.csv)\n");
  const CliResult shard =
      tabletop({"run", kConfig, "--shard", "1/2", "--out", (root_ / "sh").string(), "-q"});
  ASSERT_EQ(shard.status, 0) << shard.err;
  const fs::path dir = root_ / "sh" / "example" / "ci.shard-1-of-2";
  const CliResult s = tabletop({"summarize", dir.string(), "--out", (root_ / "s").string()});
  EXPECT_EQ(s.status, 2);
  EXPECT_EQ(s.err, "tabletop: error: " + dir.string() +
                       ": a shard, not a run; merge its shards first (tabletop merge)\n");
  EXPECT_FALSE(fs::exists(root_ / "s"));
}

}  // namespace
}  // namespace tabletop::testing
