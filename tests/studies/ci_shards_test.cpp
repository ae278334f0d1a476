// Sharded runs of every study: its ci.yaml run as 1, 2 and 3 shards (`tabletop run --shard K/N`)
// and merged (`tabletop merge`) gives the trial tables and the report tables of the unsharded run
// byte for byte, and `tabletop compare` finds 0 differences. Figures are not drawn here (the
// plot script is pointed at nothing): they are drawn from the same tables, and the tables are
// what is compared.
#include <gtest/gtest.h>

#include <string>

#include "../cli_util.hpp"
#include "every_study.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

class CiShards : public ::testing::TestWithParam<std::string> {};

void expect_same_file(const fs::path& a, const fs::path& b) {
  ASSERT_TRUE(fs::exists(a)) << a;
  ASSERT_TRUE(fs::exists(b)) << b;
  EXPECT_TRUE(slurp(a) == slurp(b)) << a << " and " << b << " differ";
}

TEST_P(CiShards, MergedShardsGiveTheUnshardedRunsTables) {
  const std::string study = GetParam();
  const fs::path root = fresh_dir("shards_" + study);
  const std::vector<std::string> env = without_figures(root);
  const std::string config =
      (fs::path(TABLETOP_SOURCE_DIR) / "experiments" / study / "ci.yaml").string();
  const CliResult single =
      run_tabletop({"run", config, "--out", (root / "single").string(), "-q"}, root / "io", env);
  ASSERT_EQ(single.status, 0) << single.err;
  const fs::path unsharded = root / "single" / study / "ci";

  for (int n = 1; n <= 3; ++n) {
    SCOPED_TRACE(std::to_string(n) + " shard(s)");
    const fs::path shards = root / ("shards" + std::to_string(n));
    std::vector<std::string> merge{"merge"};
    for (int k = 1; k <= n; ++k) {
      const std::string spec = std::to_string(k) + "/" + std::to_string(n);
      const CliResult r = run_tabletop(
          {"run", config, "--shard", spec, "--out", shards.string(), "-q"}, root / "io", env);
      ASSERT_EQ(r.status, 0) << spec << ": " << r.err;
      const fs::path dir =
          shards / study / ("ci.shard-" + std::to_string(k) + "-of-" + std::to_string(n));
      EXPECT_EQ(r.out, dir.string() + "\n");
      EXPECT_TRUE(fs::exists(dir / "shard.json"));
      EXPECT_FALSE(fs::exists(dir / "trials.csv")) << "a shard aggregates nothing";
      merge.push_back(dir.string());
    }
    const fs::path out = root / ("merged" + std::to_string(n));
    merge.insert(merge.end(), {"--out", out.string(), "-q"});
    const CliResult m = run_tabletop(merge, root / "io", env);
    ASSERT_EQ(m.status, 0) << m.err;
    const fs::path merged = out / study / "ci";
    EXPECT_EQ(m.out, merged.string() + "\n");

    for (const char* f : {"trials.csv", "curves.csv", "config.resolved.yaml"})
      if (fs::exists(unsharded / f)) expect_same_file(merged / f, unsharded / f);
    int tables = 0;
    for (const auto& e : fs::directory_iterator(unsharded / "tables")) {
      expect_same_file(merged / "tables" / e.path().filename(), e.path());
      ++tables;
    }
    EXPECT_GT(tables, 0);
    const CliResult c =
        run_tabletop({"compare", merged.string(), unsharded.string()}, root / "io", env);
    EXPECT_EQ(c.status, 0) << c.out;
    EXPECT_NE(c.out.find("SAME: 0 value(s) differ"), std::string::npos) << c.out;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryStudy, CiShards, every_study(), study_test_name);

}  // namespace
}  // namespace tabletop::testing
