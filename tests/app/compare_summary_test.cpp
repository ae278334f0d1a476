// `tabletop compare A B --summary`: the headline metric per method of two runs, their
// difference and a paired test, checked against the runs' own trials.csv and core's Wilcoxon.
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../cli_util.hpp"
#include "tabletop/core/stats.hpp"
#include "tabletop/core/table.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

const char* kTiny =
    "study: occupancy-kernels\nscenes: 3\nscene:\n  cols: 16\n  rows: 16\n  objects: 2\n"
    "gp:\n  kernels: [SE, NN]\n  free_samples: [20]\n  max_occupied_samples: 10\n";

// The auc_unobserved of each scene for one kernel, from a run's trials.csv.
std::map<std::string, double> auc_by_scene(const fs::path& run, const std::string& kernel) {
  const Table t = Table::from_csv(slurp(run / "trials.csv"), "trials.csv");
  std::map<std::string, double> v;
  for (std::size_t r = 0; r < t.size(); ++r)
    if (t.text(r, "kernel") == kernel)
      v[format_cell(t.rows()[r][t.column("scene")])] = *t.number(r, "auc_unobserved");
  return v;
}

std::string g4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

TEST(CompareSummary, HeadlineMetricPerMethodWithPairedTest) {
  const fs::path dir = fresh_dir("compare_summary");
  write_text(dir / "probit.yaml", kTiny);
  write_text(dir / "logistic.yaml", std::string(kTiny) + "  likelihood: logistic\n");
  const std::string out = (dir / "results").string();
  for (const char* name : {"probit", "logistic"}) {
    const CliResult r = run_tabletop(
        {"run", (dir / (std::string(name) + ".yaml")).string(), "--out", out, "-q"}, dir / name);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const fs::path a = dir / "results/occupancy-kernels/probit";
  const fs::path b = dir / "results/occupancy-kernels/logistic";
  const CliResult r = run_tabletop({"compare", a.string(), b.string(), "--summary"}, dir / "cmp");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("occupancy-kernels: auc_unobserved (higher is better)", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("pairs: the same scene in both"), std::string::npos) << r.out;
  for (const std::string kernel : {"SE", "NN"}) {
    const auto xa = auc_by_scene(a, kernel), xb = auc_by_scene(b, kernel);
    ASSERT_EQ(xa.size(), 3u);
    std::vector<double> va, vb;
    double ma = 0, mb = 0;
    int better = 0;
    for (const auto& [scene, x] : xa) {
      va.push_back(x), vb.push_back(xb.at(scene));
      ma += x / 3, mb += xb.at(scene) / 3;
      better += xb.at(scene) > x;
    }
    const PairedTest w = wilcoxon_signed_rank(vb, va);
    const std::string row = "| " + kernel + " 20 | 3 | " + g4(ma) + " | 3 | " + g4(mb) + " | " +
                            g4(mb - ma) + " | 3 | " + std::to_string(better) + " | " +
                            (w.n > 0 ? g4(w.p_value) : std::string("(all equal)")) + " |\n";
    EXPECT_NE(r.out.find(row), std::string::npos) << row << "\nin\n" << r.out;
  }
  EXPECT_EQ(r.out.find("Warning"), std::string::npos) << r.out;  // the same seed: paired

  // Another seed draws other scenes under the same scene numbers: said, with the seeds.
  write_text(dir / "reseeded.yaml", std::string(kTiny) + "seed: 5\n");
  ASSERT_EQ(
      run_tabletop({"run", (dir / "reseeded.yaml").string(), "--out", out, "-q"}, dir / "reseeded")
          .status,
      0);
  const fs::path c = dir / "results/occupancy-kernels/reseeded";
  const CliResult rc = run_tabletop({"compare", a.string(), c.string(), "--summary"}, dir / "c3");
  ASSERT_EQ(rc.status, 0) << rc.err;
  const std::string seed_a = std::to_string(
      nlohmann::json::parse(slurp(a / "manifest.json")).at("seed").get<std::uint64_t>());
  ASSERT_NE(seed_a, "5");
  EXPECT_NE(rc.out.find("\nWarning: A ran with seed " + seed_a +
                        ", B with seed 5: their trials "
                        "of the same scene were drawn differently, so the pairs and the Wilcoxon "
                        "test do not apply; compare the means.\n"),
            std::string::npos)
      << rc.out;
  EXPECT_NE(rc.out.find("\n  seed: " + seed_a + " | 5\n"), std::string::npos) << rc.out;

  // Not a run, and runs of two studies: one-line errors, exit 2.
  const CliResult bad =
      run_tabletop({"compare", a.string(), dir.string(), "--summary"}, dir / "c2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err,
            "tabletop: error: " + dir.string() + ": not a run directory (no manifest.json)\n");
}

}  // namespace
}  // namespace tabletop::testing
