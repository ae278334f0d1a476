#include "tabletop/core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "tabletop/core/rng.hpp"

namespace tabletop {
namespace {

TEST(ParallelForTest, CallsEveryIndexExactlyOnce) {
  for (int jobs : {1, 2, 8}) {
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{1000}}) {
      std::vector<std::atomic<int>> calls(n);
      std::atomic<int> out_of_range{0};
      parallel_for(n, jobs, [&](std::size_t i) {
        if (i >= n) {
          ++out_of_range;
          return;
        }
        ++calls[i];
      });
      EXPECT_EQ(out_of_range.load(), 0) << "jobs " << jobs << " n " << n;
      for (std::size_t i = 0; i < n; ++i)
        ASSERT_EQ(calls[i].load(), 1) << "jobs " << jobs << " n " << n << " index " << i;
    }
  }
}

TEST(ParallelForTest, ExceptionInOneItemIsRethrown) {
  for (int jobs : {1, 2, 8}) {
    try {
      parallel_for(1000, jobs, [](std::size_t i) {
        if (i == 17) throw std::runtime_error("item 17 failed");
      });
      ADD_FAILURE() << "expected the item's exception, jobs " << jobs;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "item 17 failed") << "jobs " << jobs;
    }
  }
}

TEST(ParallelForTest, SerialRunStopsAtTheFirstFailure) {
  // On the calling thread items run in index order, so none after the failing one starts.
  std::vector<int> started;
  EXPECT_THROW(parallel_for(100, 1,
                            [&](std::size_t i) {
                              started.push_back(static_cast<int>(i));
                              if (i == 5) throw std::invalid_argument("bad item");
                            }),
               std::invalid_argument);
  EXPECT_EQ(started, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST(ParallelForTest, ResultsDoNotDependOnTheNumberOfJobs) {
  auto run = [](int jobs) {
    std::vector<double> out(500);
    parallel_for(out.size(), jobs, [&](std::size_t i) {
      Rng rng = Rng::derive(42, "parallel_test", i);
      double s = 0;
      for (int k = 0; k < 100; ++k) s += rng.normal();
      out[i] = s;
    });
    return out;
  };
  const std::vector<double> serial = run(1);
  EXPECT_EQ(run(2), serial);
  EXPECT_EQ(run(8), serial);
}

}  // namespace
}  // namespace tabletop
