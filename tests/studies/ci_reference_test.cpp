// Regenerating the CI results: every study's experiments/<study>/ci.yaml is run through the
// `tabletop` command and its tables are compared with `tabletop compare` against the reference
// committed in tests/reference/<study>/ci/tables/ (see tests/reference/README.md for how to
// regenerate one when a change alters results on purpose). The same run's report.md is read for
// a labelling slip no table comparison sees: a column headed with a table's title.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../cli_util.hpp"
#include "every_study.hpp"

namespace tabletop::testing {
namespace {

namespace fs = std::filesystem;

// The references were produced by these configs on this project's machine kind (Debian 12,
// OpenBLAS 0.3.21), where a rerun reproduces them exactly (0 differences at any tolerance).
// OpenBLAS picks its kernels by CPU, so another CPU can round differently in the last digits and
// the hyperparameter optimisers and ICP iterations can amplify that; 1e-6 relative is far below
// any difference the studies report (AUCs, SMSEs and rates are read to 3 digits, deviations to
// 0.1 mm) and far above rounding on one machine. The absolute 1e-9 covers values that are 0 up
// to rounding (a difference of two equal means).
constexpr double kReferenceRtol = 1e-6;
constexpr double kReferenceAtol = 1e-9;

// A markdown table row's cells, trimmed: "| a | b |" -> {"a", "b"}.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row.substr(1));
  std::string cell;
  while (std::getline(in, cell, '|')) {
    const auto first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
    if (first != std::string::npos) out.push_back(cell.substr(first, last - first + 1));
  }
  return out;
}

// The report's column headers that repeat one of its section titles ("## <title>"): a study's
// label for a table's name also labels a column of that name unless the title is keyed
// "table:<name>" (harness/labels.hpp).
std::vector<std::string> columns_titled_like_sections(const fs::path& report) {
  std::ifstream in(report);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::set<std::string> titles;
  for (const auto& l : lines)
    if (l.rfind("## ", 0) == 0) titles.insert(l.substr(3));
  std::vector<std::string> found;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    if (lines[i].rfind("| ", 0) != 0 || lines[i + 1].rfind("|---", 0) != 0) continue;
    for (const auto& c : cells(lines[i]))
      if (titles.count(c)) found.push_back(c);
  }
  return found;
}

class CiReference : public ::testing::TestWithParam<std::string> {};

TEST_P(CiReference, MatchesTheCommittedReferenceResults) {
  const std::string study = GetParam();
  const fs::path reference = fs::path(TABLETOP_SOURCE_DIR) / "tests/reference" / study / "ci";
  ASSERT_TRUE(fs::exists(reference / "tables")) << "no committed reference at " << reference;
  const fs::path run = run_ci_config(study, 1);
  char rtol[32], atol[32];
  std::snprintf(rtol, sizeof rtol, "%g", kReferenceRtol);
  std::snprintf(atol, sizeof atol, "%g", kReferenceAtol);
  const CliResult r =
      run_tabletop({"compare", run.string(), reference.string(), "--rtol", rtol, "--atol", atol},
                   run.parent_path().parent_path() / "io_compare");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("SAME: 0 value(s) differ"), std::string::npos) << r.out;
  // Every reference table is regenerated (compare also fails on a table only one side has).
  int tables = 0;
  for (const auto& e : fs::directory_iterator(reference / "tables"))
    tables += e.path().extension() == ".csv";
  EXPECT_GT(tables, 0);
  ASSERT_TRUE(fs::exists(run / "report.md"));
  for (const auto& c : columns_titled_like_sections(run / "report.md"))
    ADD_FAILURE() << run / "report.md"
                  << ": a column is headed with the section title '" << c
                  << "' (key the title \"table:<name>\" in the study's labels)";
}

INSTANTIATE_TEST_SUITE_P(EveryStudy, CiReference, every_study(), study_test_name);

}  // namespace
}  // namespace tabletop::testing
