#include "tabletop/core/progress.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>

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

TEST(Progress, BeatRewritesTheLineOnlyAfterTheQuietTime) {
  std::ostringstream out;
  Progress p("study", 10, out, /*is_terminal=*/false, /*log_interval_s=*/1e9);
  p.advance(2);  // within the interval: nothing written
  EXPECT_TRUE(out.str().empty());
  p.beat(1e9);  // written less than 1e9 s ago (at construction): still nothing
  EXPECT_TRUE(out.str().empty());
  p.beat(0.0);
  EXPECT_NE(out.str().find("study: 2/10 (20%)"), std::string::npos) << out.str();
  p.finish();
  const std::string before = out.str();
  p.beat(0.0);  // after the final line: nothing more
  EXPECT_EQ(out.str(), before);
}

TEST(Heartbeat, BeatsWhileAliveAndNotAfter) {
  std::mutex m;
  std::condition_variable cv;
  int beats = 0;
  double first_elapsed = -1;
  {
    const Heartbeat h(0.01, [&](double elapsed) {
      std::lock_guard<std::mutex> lock(m);
      if (beats++ == 0) first_elapsed = elapsed;
      cv.notify_all();
    });
    std::unique_lock<std::mutex> lock(m);
    // Generous: the first beat is due after 10 ms; a loaded machine may take longer.
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return beats >= 2; }));
  }
  EXPECT_GE(first_elapsed, 0.01);  // never before its interval
  std::unique_lock<std::mutex> lock(m);
  const int at_destruction = beats;
  lock.unlock();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  lock.lock();
  EXPECT_EQ(beats, at_destruction);  // the destructor stopped the thread
}

TEST(FormatDuration, Units) {
  EXPECT_EQ(format_duration(12.34), "12.3s");
  EXPECT_EQ(format_duration(185), "3m05s");
  EXPECT_EQ(format_duration(3720), "1h02m");
  EXPECT_EQ(format_duration(-1), "?");
}

}  // namespace
}  // namespace tabletop
