#include "tabletop/core/table_ops.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tabletop {
namespace {

// Two scenes x two methods x two resolutions, one failed trial, one missing value.
Table trials() {
  Table t(std::vector<std::string>{"scene", "resolution", "method", "status", "smse", "faces"});
  t.add_row({std::int64_t{0}, std::int64_t{250}, std::string("sr"), std::string("ok"), 0.4,
             std::int64_t{10}});
  t.add_row(
      {std::int64_t{0}, std::int64_t{250}, std::string("nearest"), std::string("ok"), 0.6, Cell{}});
  t.add_row({std::int64_t{0}, std::int64_t{500}, std::string("sr"), std::string("ok"), 0.8,
             std::int64_t{12}});
  t.add_row(
      {std::int64_t{0}, std::int64_t{500}, std::string("nearest"), std::string("ok"), 0.9, Cell{}});
  t.add_row({std::int64_t{1}, std::int64_t{250}, std::string("sr"), std::string("ok"), 0.2,
             std::int64_t{14}});
  t.add_row({std::int64_t{1}, std::int64_t{250}, std::string("nearest"), std::string("error"),
             Cell{}, Cell{}});
  t.add_row({std::int64_t{1}, std::int64_t{500}, std::string("sr"), std::string("ok"), Cell{},
             std::int64_t{16}});
  t.add_row(
      {std::int64_t{1}, std::int64_t{500}, std::string("nearest"), std::string("ok"), 0.7, Cell{}});
  return t;
}

std::vector<std::string> keys(const std::vector<Group>& groups) {
  std::vector<std::string> out;
  for (const auto& g : groups) {
    std::string k;
    for (const auto& c : g.key) k += (k.empty() ? "" : "/") + format_cell(c);
    out.push_back(k + ":" + std::to_string(g.rows.size()));
  }
  return out;
}

TEST(Where, MatchesTextsPresenceStatusAndATest) {
  const Table t = trials();
  EXPECT_EQ(rows_where(t, {}).size(), 7u);  // the failed row is left out
  EXPECT_EQ(rows_where(t, Where::all()).size(), 8u);
  EXPECT_EQ(rows_where(t, {.equal = {{"method", "sr"}, {"resolution", "500"}}}),
            (std::vector<std::size_t>{2, 6}));
  EXPECT_EQ(rows_where(t, {.present = {"faces"}}).size(), 4u);
  Where w;
  w.test = [](const Table& t, std::size_t r) { return t.text(r, "scene") == "1"; };
  EXPECT_EQ(rows_where(t, w), (std::vector<std::size_t>{4, 6, 7}));
  EXPECT_EQ(values(t, "smse", {.equal = {{"method", "sr"}}}), (std::vector<double>{0.4, 0.8, 0.2}));
}

TEST(GroupBy, NestedOrderIsTheProductOfFirstAppearances) {
  const Table t = trials();
  EXPECT_EQ(keys(group_by(t, {"method", "resolution"})),
            (std::vector<std::string>{"sr/250:2", "sr/500:2", "nearest/250:1", "nearest/500:2"}));
  // The failed row's group is kept (empty) only on request.
  EXPECT_EQ(keys(group_by(t, {"method", "resolution"}, {.equal = {{"scene", "1"}}},
                          {.keep_empty = true})),
            (std::vector<std::string>{"sr/250:1", "sr/500:1", "nearest/250:0", "nearest/500:1"}));
  // Explicit levels reorder and restrict.
  EXPECT_EQ(keys(group_by(t, {"method"}, {}, {.levels = {{"method", {"nearest"}}}})),
            (std::vector<std::string>{"nearest:3"}));
}

TEST(GroupBy, FirstAppearanceOrderFollowsTheRows) {
  Table t(std::vector<std::string>{"a", "b"});
  for (const auto& [a, b] : std::vector<std::pair<const char*, const char*>>{
           {"x", "2"}, {"y", "1"}, {"x", "1"}, {"y", "2"}, {"x", "2"}})
    t.add_row({std::string(a), std::string(b)});
  EXPECT_EQ(keys(group_by(t, {"a", "b"}, {}, {.order = GroupOrder::kFirstAppearance})),
            (std::vector<std::string>{"x/2:2", "y/1:1", "x/1:1", "y/2:1"}));
  EXPECT_EQ(keys(group_by(t, {"a", "b"})),
            (std::vector<std::string>{"x/2:2", "x/1:1", "y/2:1", "y/1:1"}));
}

TEST(Summarise, StatisticsOfEachGroup) {
  const Table t = trials();
  const Table s = summarise(t, {"method"},
                            {stat("n", "smse", Stat::kN), stat("mean", "smse", Stat::kMean),
                             stat("median_x10", "smse", Stat::kMedian, 10.0),
                             stat("min", "smse", Stat::kMin), stat("max", "smse", Stat::kMax),
                             count("rows"), count("rows_500", {.equal = {{"resolution", "500"}}})});
  ASSERT_EQ(s.size(), 2u);
  // sr: 0.4, 0.8, 0.2 (one missing); nearest: 0.6, 0.9, 0.7 (the failed row left out).
  EXPECT_EQ(s.text(0, "method"), "sr");
  EXPECT_EQ(*s.number(0, "n"), 3);
  EXPECT_NEAR(*s.number(0, "mean"), (0.4 + 0.8 + 0.2) / 3, 1e-15);
  EXPECT_NEAR(*s.number(0, "median_x10"), 4.0, 1e-14);
  EXPECT_EQ(*s.number(0, "min"), 0.2);
  EXPECT_EQ(*s.number(0, "max"), 0.8);
  EXPECT_EQ(*s.number(0, "rows"), 4);
  EXPECT_EQ(*s.number(0, "rows_500"), 2);
  EXPECT_NEAR(*s.number(1, "mean"), (0.6 + 0.9 + 0.7) / 3, 1e-15);
  EXPECT_EQ(*s.number(1, "rows"), 3);
}

TEST(Summarise, IntervalAndStdAreMissingForOneValue) {
  Table t(std::vector<std::string>{"m", "v"});
  t.add_row({std::string("a"), 2.0});
  t.add_row({std::string("b"), 1.0});
  t.add_row({std::string("b"), 3.0});
  const Table s = summarise(t, {"m"}, summary_stats("v"));
  EXPECT_EQ(s.to_csv().substr(0, s.to_csv().find('\n')), "m,n,mean,std,ci95_low,ci95_high,median");
  EXPECT_FALSE(s.number(0, "std").has_value());
  EXPECT_FALSE(s.number(0, "ci95_low").has_value());
  EXPECT_EQ(*s.number(1, "std"), std::sqrt(2.0));
  // Two values: the interval is their range (mean_interval).
  EXPECT_EQ(*s.number(1, "ci95_low"), 1.0);
  EXPECT_EQ(*s.number(1, "ci95_high"), 3.0);
}

TEST(SummariseLong, OneRowPerGroupAndMetricWithoutEmptyOnes) {
  const Table s = summarise_long(trials(), {"resolution", "method"}, {"smse", "faces"});
  std::vector<std::string> got;
  for (std::size_t r = 0; r < s.size(); ++r)
    got.push_back(s.text(r, "resolution") + "/" + s.text(r, "method") + "/" + s.text(r, "metric") +
                  "/" + s.text(r, "n"));
  EXPECT_EQ(got,
            (std::vector<std::string>{"250/sr/smse/2", "250/sr/faces/2", "250/nearest/smse/1",
                                      "500/sr/smse/1", "500/sr/faces/2", "500/nearest/smse/2"}));
}

TEST(Pivot, ColumnsPerValueOfTheAcrossColumns) {
  const Table p = pivot(trials(), {"method"}, {"resolution"},
                        {{"smse", [](const Table& t, const std::vector<std::size_t>& rows) {
                            return mean_pm_std(summarize(values(t, "smse", rows)), 2);
                          }}});
  EXPECT_EQ(p.to_csv(),
            "method,smse_250,smse_500\n"
            "sr,0.30 ± 0.14,0.80 ± 0.00\n"
            "nearest,0.60 ± 0.00,0.80 ± 0.14\n");
  // An empty name leaves just the values; a combination without rows gives the cell of none.
  Table t(std::vector<std::string>{"set", "model", "auc"});
  t.add_row({std::string("pencils"), std::string("SVM"), 0.9});
  t.add_row({std::string("mugs"), std::string("Log"), 0.7});
  EXPECT_EQ(pivot(t, {"set"}, {"model"}, {first("", "auc")}).to_csv(),
            "set,SVM,Log\npencils,0.9,\nmugs,,0.7\n");
}

TEST(PairedValues, PairsByKeyAndDropsUnmatched) {
  const Table t = trials();
  std::vector<double> a, b;
  paired_values(t, "scene", {.equal = {{"method", "sr"}, {"resolution", "250"}}}, "smse",
                {.equal = {{"method", "nearest"}, {"resolution", "250"}}}, "smse", a, b);
  // Scene 1's nearest trial failed: only scene 0 pairs.
  EXPECT_EQ(a, std::vector<double>{0.4});
  EXPECT_EQ(b, std::vector<double>{0.6});
}

TEST(MeanPmStd, FormatsAndIsEmptyWithoutValues) {
  EXPECT_EQ(format_cell(mean_pm_std(summarize({0.91234}), 3)), "0.912 ± 0.000");
  EXPECT_EQ(format_cell(mean_pm_std(summarize({}), 3)), "");
}

}  // namespace
}  // namespace tabletop
