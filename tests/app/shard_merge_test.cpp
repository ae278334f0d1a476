// `tabletop run --shard` and `tabletop merge` on the example study: what a shard holds, and every
// refusal of merge (a missing shard, a shard twice, shards of another config or seed or count, a
// damaged trial, an unfinished shard): one line naming it, exit 2, and nothing written.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "../cli_util.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

const std::string kConfig =
    (fs::path(TABLETOP_SOURCE_DIR) / "experiments" / "example" / "ci.yaml").string();

class ShardMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = per_test_dir("shard_merge");
    env_ = without_figures(root_);
  }
  // Runs shard K of N of the example ci.yaml into root/<out>; returns its directory.
  fs::path shard(int k, int n, const std::string& out = "shards",
                 const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"run",     kConfig,
                                  "--shard", std::to_string(k) + "/" + std::to_string(n),
                                  "--out",   (root_ / out).string(),
                                  "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = run_tabletop(args, root_ / "io", env_);
    EXPECT_EQ(r.status, 0) << r.err;
    return root_ / out / "example" / ("ci.shard-" + std::to_string(k) + "-of-" + std::to_string(n));
  }
  CliResult merge(const std::vector<fs::path>& shards) {
    std::vector<std::string> args{"merge"};
    for (const auto& s : shards) args.push_back(s.string());
    args.insert(args.end(), {"--out", (root_ / "merged").string(), "-q"});
    return run_tabletop(args, root_ / "io", env_);
  }
  // A refusal: exit 2, one line naming `what`, and no run directory (nor its staging) written.
  void expect_refused(const CliResult& r, const std::string& what) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("tabletop: error: ", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(root_ / "merged" / "example")) << "merge wrote something";
  }
  fs::path root_;
  std::vector<std::string> env_;
};

TEST_F(ShardMerge, AShardHoldsEveryNthTrialAndItsManifest) {
  const fs::path dir = shard(2, 3);
  const nlohmann::json m = nlohmann::json::parse(slurp(dir / "shard.json"));
  EXPECT_EQ(m.at("shard"), 2);
  EXPECT_EQ(m.at("shards"), 3);
  const auto n = m.at("num_trials").get<std::size_t>();
  ASSERT_GE(n, 3u);
  std::vector<std::size_t> expected;
  for (std::size_t i = 1; i < n; i += 3) expected.push_back(i);  // trial i is in shard i % 3 + 1
  EXPECT_EQ(m.at("trials").get<std::vector<std::size_t>>(), expected);
  EXPECT_EQ(m.at("identity_sha256").get<std::string>().size(), 64u);
  EXPECT_FALSE(m.at("build").get<std::string>().empty());
  EXPECT_FALSE(m.at("host").get<std::string>().empty());
  for (std::size_t i : expected) {
    char name[40];
    std::snprintf(name, sizeof name, "trial-%06zu.json", i);
    EXPECT_TRUE(fs::exists(dir / "trials" / name)) << name;
  }
  EXPECT_TRUE(fs::exists(dir / "config.resolved.yaml"));
  EXPECT_FALSE(fs::exists(dir / "trials.csv"));
  EXPECT_FALSE(fs::exists(dir.parent_path() / ".ci.shard-2-of-3.trials")) << "store left behind";
  // A second run of the same shard is refused like a second run of a run.
  const CliResult again =
      run_tabletop({"run", kConfig, "--shard", "2/3", "--out", (root_ / "shards").string(), "-q"},
                   root_ / "io", env_);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("the shard directory exists"), std::string::npos) << again.err;
}

TEST_F(ShardMerge, BadShardSpecificationsAreOneLineErrors) {
  for (const std::string bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/2", "1/3/4", ""}) {
    const CliResult r =
        run_tabletop({"run", kConfig, "--shard", bad, "--out", (root_ / "bad").string(), "-q"},
                     root_ / "io", env_);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--shard '" + bad + "': must be K/N with 1 <= K <= N"), std::string::npos)
        << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(root_ / "bad" / "example")) << bad;
  }
}

TEST_F(ShardMerge, RefusesAMissingShard) {
  const fs::path s1 = shard(1, 3), s2 = shard(2, 3);
  expect_refused(merge({s1, s2}), "missing shard(s) of 3 of run ci: " +
                                      (s1.parent_path() / "ci.shard-3-of-3").string());
}

TEST_F(ShardMerge, RefusesTheSameShardTwice) {
  const fs::path s1 = shard(1, 2), s2 = shard(2, 2);
  expect_refused(merge({s1, s2, s1}), s1.string() + ": shard 1 of 2 again (also " + s1.string());
}

TEST_F(ShardMerge, RefusesShardsOfAnotherConfigOrSeed) {
  const fs::path s1 = shard(1, 2);
  const fs::path other_seed = shard(2, 2, "seed", {"--set", "seed=99"});
  expect_refused(merge({s1, other_seed}),
                 other_seed.string() + ": a shard of another config, seed or study");
  const fs::path other_value = shard(2, 2, "value", {"--set", "scenes=3"});
  expect_refused(merge({s1, other_value}),
                 other_value.string() + ": a shard of another config, seed or study");
}

TEST_F(ShardMerge, RefusesShardsOfAnotherCount) {
  const fs::path a = shard(1, 2), b = shard(2, 3), c = shard(3, 3);
  expect_refused(merge({a, b, c}),
                 b.string() + ": shard 2 of 3, but " + a.string() + " is of 2 shards");
}

TEST_F(ShardMerge, RefusesADamagedTrial) {
  const fs::path s1 = shard(1, 2), s2 = shard(2, 2);
  const fs::path trial = s2 / "trials" / "trial-000001.json";
  std::string text = slurp(trial);
  const auto at = text.find("\"status\"");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, " ");
  write_text(trial, text);
  expect_refused(merge({s1, s2}), trial.string() + ": checksum mismatch");
}

TEST_F(ShardMerge, RefusesAnUnfinishedShard) {
  const fs::path s1 = shard(1, 2), s2 = shard(2, 2);
  fs::remove(s2 / "shard.json");
  expect_refused(merge({s1, s2}), s2.string() + ": not a finished shard (no shard.json");
  expect_refused(merge({s1, root_ / "nowhere"}),
                 (root_ / "nowhere").string() + ": no such shard directory");
}

TEST_F(ShardMerge, RefusesAnEditedShardConfig) {
  const fs::path s1 = shard(1, 2), s2 = shard(2, 2);
  const fs::path yaml = s1 / "config.resolved.yaml";
  std::string text = slurp(yaml);
  const auto at = text.find("seed: ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 6, "seed: 7");  // seed: 7<old digits>
  write_text(yaml, text);
  expect_refused(merge({s1, s2}),
                 yaml.string() + ": does not resolve to the config the shards ran");
}

TEST_F(ShardMerge, MergesIntoTheShardsResultsRootByDefaultAndRefusesToReplaceARun) {
  const fs::path s1 = shard(1, 2), s2 = shard(2, 2);
  const CliResult r = run_tabletop({"merge", s1.string(), s2.string(), "-q"}, root_ / "io", env_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, (root_ / "shards" / "example" / "ci").string() + "\n");
  const CliResult again =
      run_tabletop({"merge", s1.string(), s2.string(), "-q"}, root_ / "io", env_);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("the run directory exists"), std::string::npos) << again.err;
  const CliResult forced =
      run_tabletop({"merge", s1.string(), s2.string(), "--force", "-q"}, root_ / "io", env_);
  EXPECT_EQ(forced.status, 0) << forced.err;
  const nlohmann::json m =
      nlohmann::json::parse(slurp(root_ / "shards" / "example" / "ci" / "manifest.json"));
  const std::string notes = m.dump();
  EXPECT_NE(notes.find("shard 1 of 2"), std::string::npos) << notes;
  EXPECT_NE(notes.find("shard 2 of 2"), std::string::npos) << notes;
  EXPECT_NE(notes.find("merged_from"), std::string::npos) << notes;
}

// Each shard records what chose its rounding (CPU, OpenBLAS and its kernels, the OPENBLAS_*
// environment); merge notes it per shard and says so when the shards were made differently.
TEST_F(ShardMerge, NotesWhatMadeEachShardAndWhenTheShardsDiffer) {
  const fs::path s1 = shard(1, 2), s2 = shard(2, 2);
  nlohmann::json j2 = nlohmann::json::parse(slurp(s2 / "shard.json"));
  ASSERT_TRUE(j2.contains("cpu") && j2.contains("blas")) << j2.dump();
  ASSERT_TRUE(j2.at("environment").is_object()) << j2.dump();
  EXPECT_NE(j2.at("blas").get<std::string>().find("OpenBLAS"), std::string::npos) << j2.dump();
  const auto notes_of_merge = [&]() {
    const CliResult r = merge({s1, s2});
    EXPECT_EQ(r.status, 0) << r.err;
    const nlohmann::json m =
        nlohmann::json::parse(slurp(root_ / "merged" / "example" / "ci" / "manifest.json"));
    fs::remove_all(root_ / "merged");
    return m.at("notes");
  };
  const nlohmann::json alike = notes_of_merge();
  const std::string cpu = j2.at("cpu").get<std::string>();
  EXPECT_NE(alike.at("shard 2 of 2").get<std::string>().find(", cpu " + cpu + ", blas "),
            std::string::npos)
      << alike.dump();
  EXPECT_FALSE(alike.contains("shards_made_differently")) << alike.dump();

  j2["cpu"] = "another CPU";
  std::ofstream(s2 / "shard.json") << j2.dump(2);
  const nlohmann::json differ = notes_of_merge();
  EXPECT_NE(differ.at("shard 2 of 2").get<std::string>().find(", cpu another CPU, "),
            std::string::npos)
      << differ.dump();
  EXPECT_NE(differ.at("shards_made_differently").get<std::string>().find("last digits"),
            std::string::npos)
      << differ.dump();

  // A shard of an older build recorded none of it: merged all the same, and that counts as made
  // differently from one that did.
  j2.erase("cpu"), j2.erase("blas"), j2.erase("environment");
  std::ofstream(s2 / "shard.json") << j2.dump(2);
  const nlohmann::json older = notes_of_merge();
  EXPECT_EQ(older.at("shard 2 of 2").get<std::string>().find(", cpu "), std::string::npos)
      << older.dump();
  EXPECT_TRUE(older.contains("shards_made_differently")) << older.dump();
}

}  // namespace
}  // namespace tabletop::testing
