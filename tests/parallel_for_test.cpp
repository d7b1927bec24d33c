// parallel_for: every job runs exactly once whatever the thread count, and a failing job's
// exception reaches the caller, the lowest-numbered one when several fail.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "evodyn/base/parallel_for.hpp"

namespace evodyn {
namespace {

TEST(ParallelFor, RunsEveryJobOnceOnOneOrManyThreads) {
  for (const int threads : {1, 2, 3, 0, 64}) {
    std::vector<std::atomic<int>> runs(101);
    parallel_for(runs.size(), threads, [&](std::size_t i) { runs[i].fetch_add(1); });
    for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].load(), 1) << "job " << i << ", threads " << threads;
  }
  parallel_for(0, 2, [](std::size_t) { FAIL() << "no job to run"; });
}

TEST(ParallelFor, RethrowsTheLowestNumberedFailure) {
  for (const int threads : {1, 2, 4}) {
    try {
      parallel_for(50, threads, [](std::size_t i) {
        if (i == 7 || i == 8 || i == 30) throw std::runtime_error("job " + std::to_string(i));
      });
      FAIL() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      // With several threads job 8 may throw first; job 7 started no later, so it is reported.
      EXPECT_STREQ(e.what(), "job 7") << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace evodyn
