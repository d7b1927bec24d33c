// The cache of computed values behind the genomes' bodies: one computation per key however many
// threads ask, errors remembered, the least recently asked key dropped past the capacity.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "evodyn/base/computed_cache.hpp"

namespace evodyn {
namespace {

using Cache = ComputedCache<int, int>;

TEST(ComputedCache, ComputesEachKeyOnceAndCountsHitsAndMisses) {
  Cache cache(8);
  int computations = 0;
  auto square = [&](int k) { ++computations; return std::make_shared<int>(k * k); };
  EXPECT_EQ(*cache.get(3, square), 9);
  EXPECT_EQ(*cache.get(3, square), 9);
  EXPECT_EQ(*cache.get(4, square), 16);
  EXPECT_EQ(computations, 2);
  EXPECT_EQ(cache.counts().hits, 1u);
  EXPECT_EQ(cache.counts().misses, 2u);
}

TEST(ComputedCache, ThreadsAskingForOneKeyShareOneComputation) {
  Cache cache(8);
  std::atomic<int> computations{0};
  std::vector<std::shared_ptr<const int>> seen(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < seen.size(); ++t)
    threads.emplace_back([&, t] {
      seen[t] = cache.get(7, [&](int k) {
        ++computations;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the others arrive meanwhile
        return std::make_shared<int>(k);
      });
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(computations.load(), 1);
  for (const auto& value : seen) EXPECT_EQ(value, seen.front()) << "the very same value";
}

TEST(ComputedCache, AFailedComputationIsRethrownWithoutComputingAgain) {
  Cache cache(8);
  int computations = 0;
  auto fail = [&](int) -> std::shared_ptr<int> {
    ++computations;
    throw std::runtime_error("no body");
  };
  for (int ask = 0; ask < 2; ++ask) {
    try {
      cache.get(1, fail);
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "no body");
    }
  }
  EXPECT_EQ(computations, 1);
}

TEST(ComputedCache, DropsTheLeastRecentlyAskedKeyPastItsCapacity) {
  Cache cache(2);
  int computations = 0;
  auto same = [&](int k) { ++computations; return std::make_shared<int>(k); };
  const auto one = cache.get(1, same);
  cache.get(2, same);
  cache.get(1, same);  // 2 is now the least recent
  cache.get(3, same);  // drops 2
  EXPECT_EQ(computations, 3);
  EXPECT_EQ(cache.get(1, same), one) << "1 stayed";
  cache.get(2, same);
  EXPECT_EQ(computations, 4) << "2 was dropped and computed again";
}

}  // namespace
}  // namespace evodyn
