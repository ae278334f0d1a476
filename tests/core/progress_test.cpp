#include "tabletop/core/progress.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace tabletop {
namespace {

TEST(Progress, FinalLineCountsEveryItem) {
  std::ostringstream out;
  Progress p("study", 4, out, /*is_terminal=*/false, /*log_interval_s=*/1e9);
  p.advance(3);
  p.advance();
  p.finish();
  EXPECT_NE(out.str().find("study: 4/4 (100%)"), std::string::npos) << out.str();
  p.finish();  // a second finish writes nothing
  EXPECT_EQ(out.str().find("study: 4/4", out.str().find('\n') + 1), std::string::npos);
}

TEST(Progress, SkippedItemsCountButGiveNoEta) {
  // Items taken from an interrupted run cost no time: with only skipped items done there is no
  // rate yet, so the ETA is unknown rather than near zero.
  std::ostringstream out;
  Progress p("study", 200, out, /*is_terminal=*/false, /*log_interval_s=*/0.0);
  p.skip(95);
  p.advance(0);  // prints (interval 0)
  const std::string line = out.str();
  EXPECT_NE(line.find("study: 95/200 (48%)"), std::string::npos) << line;
  EXPECT_NE(line.find("ETA ?"), std::string::npos) << line;
}

TEST(Progress, QuietWritesNothing) {
  std::ostringstream out;
  Progress p("study", 2, out, false, 0.0, /*quiet=*/true);
  p.advance(2);
  p.finish();
  EXPECT_TRUE(out.str().empty());
}

TEST(FormatDuration, Units) {
  EXPECT_EQ(format_duration(12.34), "12.3s");
  EXPECT_EQ(format_duration(185), "3m05s");
  EXPECT_EQ(format_duration(3720), "1h02m");
  EXPECT_EQ(format_duration(-1), "?");
}

}  // namespace
}  // namespace tabletop
