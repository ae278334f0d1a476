#include "tabletop/core/table.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string describe(const Cell& c) {
  static const char* const kKinds[] = {"missing", "int", "double", "string"};
  return std::string(kKinds[c.index()]) + " '" + format_cell(c) + "'";
}

// The message of the DataError that parsing `csv` throws, or "" when it parses.
std::string csv_error(const std::string& csv) {
  try {
    Table::from_csv(csv, "bad.csv");
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

TEST(TableTest, CsvRoundTripKeepsEveryCell) {
  Table t({"name", "count", "value", "note"});
  t.add_row({std::string("plain"), std::int64_t{3}, 0.1, std::monostate{}});
  t.add_row({std::string("with, comma"), std::int64_t{-7}, 1e-300, std::string("say \"hi\"")});
  t.add_row({std::string("two\nlines"), std::monostate{}, -2.5, std::string("\"q\", and \"\"")});
  t.add_row({std::monostate{}, std::int64_t{9007199254740993}, 0.1 + 0.2, std::string("end,")});
  t.add_row({std::monostate{}, std::monostate{}, std::monostate{}, std::monostate{}});
  const std::string csv = t.to_csv();
  const Table back = Table::from_csv(csv, "round.csv");
  EXPECT_EQ(back.columns(), t.columns());
  ASSERT_EQ(back.size(), t.size()) << csv;
  for (std::size_t r = 0; r < t.size(); ++r)
    for (std::size_t c = 0; c < t.columns().size(); ++c)
      EXPECT_TRUE(back.rows()[r][c] == t.rows()[r][c])
          << "row " << r << " column " << t.columns()[c] << ": " << describe(back.rows()[r][c])
          << " vs " << describe(t.rows()[r][c]) << "\n"
          << csv;
  // Writing the parsed table again gives the same bytes.
  EXPECT_EQ(back.to_csv(), csv);
}

TEST(TableTest, QuotedHeaderAndCrLfAreRead) {
  const Table t = Table::from_csv("\"a,b\",c\r\n1,\"x\r\ny\"\r\n", "crlf.csv");
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"a,b", "c"}));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.number(0, "a,b"), 1.0);
  // A line break inside quotes is kept as written.
  EXPECT_EQ(t.text(0, "c"), "x\r\ny");
}

TEST(TableTest, IntegersAndDoublesAreTypedOnRead) {
  const Table t = Table::from_csv("i,d,s,m\n42,2.5,abc,\n-3,1e-3,4x,\n", "typed.csv");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<std::int64_t>(t.rows()[0][0]));
  EXPECT_TRUE(std::holds_alternative<double>(t.rows()[0][1]));
  EXPECT_TRUE(std::holds_alternative<std::string>(t.rows()[0][2]));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows()[0][3]));
  EXPECT_EQ(std::get<std::int64_t>(t.rows()[1][0]), -3);
  EXPECT_EQ(std::get<double>(t.rows()[1][1]), 1e-3);
  EXPECT_EQ(std::get<std::string>(t.rows()[1][2]), "4x");
  EXPECT_EQ(t.number(0, "i"), 42.0);
  EXPECT_EQ(t.number(0, "s"), std::nullopt);
  EXPECT_EQ(t.number(0, "m"), std::nullopt);
  EXPECT_EQ(t.text(0, "m"), "");
}

TEST(TableTest, DoublesUseTheShortestRoundTripText) {
  EXPECT_EQ(format_cell(0.1), "0.1");
  EXPECT_EQ(format_cell(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_cell(1e-300), "1e-300");
  EXPECT_EQ(format_cell(-2.5), "-2.5");
  EXPECT_EQ(format_cell(1.0 / 3.0), "0.3333333333333333");
  // Integral values carry no decimal point or exponent.
  EXPECT_EQ(format_cell(3.0), "3");
  EXPECT_EQ(format_cell(123456.0), "123456");
  EXPECT_EQ(format_cell(std::int64_t{-9007199254740993}), "-9007199254740993");
  EXPECT_EQ(format_cell(std::string("text")), "text");
  EXPECT_EQ(format_cell(std::monostate{}), "");
}

TEST(TableTest, FormattedDoublesParseBackExactly) {
  Rng rng(99);
  for (int i = 0; i < 2000; ++i) {
    const double v = rng.normal() * std::pow(10.0, rng.uniform(-30.0, 30.0));
    const std::string s = format_cell(v);
    double back = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), back);
    ASSERT_TRUE(ec == std::errc() && ptr == s.data() + s.size()) << s;
    EXPECT_EQ(back, v) << s;
    // Shortest: at most 17 significant digits plus sign, point and exponent.
    EXPECT_LE(s.size(), 24u) << s;
  }
}

TEST(TableTest, NonFiniteNumbersAreMissing) {
  EXPECT_TRUE(std::holds_alternative<std::monostate>(number_cell(kNaN)));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(number_cell(kInf)));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(number_cell(-kInf)));
  const Cell c = number_cell(2.5);
  ASSERT_TRUE(std::holds_alternative<double>(c));
  EXPECT_EQ(std::get<double>(c), 2.5);
  // A NaN stored directly is still written as an empty cell.
  EXPECT_EQ(format_cell(Cell{kNaN}), "");
}

TEST(TableTest, AddByNameLeavesOtherColumnsMissing) {
  Table t({"a", "b", "c"});
  t.add({{"c", std::int64_t{5}}, {"a", std::string("x")}});
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.text(0, "a"), "x");
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows()[0][1]));
  EXPECT_EQ(t.number(0, "c"), 5.0);
  EXPECT_TRUE(t.has_column("b"));
  EXPECT_FALSE(t.has_column("d"));
  EXPECT_THROW(t.column("d"), DataError);
  EXPECT_THROW(t.add({{"d", std::int64_t{1}}}), DataError);
  EXPECT_THROW(t.add_row({std::int64_t{1}}), std::logic_error);
}

TEST(TableTest, RaggedRowIsADataErrorNamingTheSource) {
  EXPECT_EQ(csv_error("a,b\n1,2\n3\n"), "bad.csv: record 3 has 1 fields, the header has 2");
  EXPECT_EQ(csv_error("a,b\n1,2,3\n"), "bad.csv: record 2 has 3 fields, the header has 2");
}

TEST(TableTest, UnterminatedQuoteIsADataErrorNamingTheSource) {
  const std::string e = csv_error("a,b\n1,\"abc\n");
  EXPECT_TRUE(starts_with(e, "bad.csv:")) << e;
  EXPECT_NE(e.find("unterminated quote"), std::string::npos) << e;
}

TEST(TableTest, EmptyTextIsADataError) {
  EXPECT_EQ(csv_error(""), "bad.csv: empty table (no header line)");
}

TEST(TableTest, HeaderOnlyGivesAnEmptyTable) {
  const Table t = Table::from_csv("x,y\n", "header.csv");
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(t.size(), 0u);
}

TEST(TableTest, MarkdownHasHeaderRuleAndRoundedRows) {
  Table t({"name", "x", "n"});
  t.add_row({std::string("a|b"), 3.14159265, std::int64_t{12}});
  t.add_row({std::monostate{}, kNaN, std::int64_t{7}});
  t.add_row({std::string("c"), 1234567.0, std::monostate{}});
  EXPECT_EQ(t.to_markdown(4),
            "| name | x | n |\n"
            "|---|---|---|\n"
            "| a/b | 3.142 | 12 |\n"
            "|  |  | 7 |\n"
            "| c | 1.235e+06 |  |\n");
}

TEST(Row, SetsCellsByNameAndLeavesTheRestMissing) {
  Table t(std::vector<std::string>{"method", "auc", "n"});
  Row r(t.columns());
  r["n"] = std::int64_t{3};
  r["method"] = std::string("SE");
  t.add_row(r);
  EXPECT_EQ(t.to_csv(), "method,auc,n\nSE,,3\n");
  EXPECT_THROW(r["aux"], std::logic_error);
  Row other(std::vector<std::string>{"method", "n"});
  EXPECT_THROW(t.add_row(other), std::logic_error);
}

}  // namespace
}  // namespace tabletop
