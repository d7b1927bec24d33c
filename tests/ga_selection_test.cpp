// Sigma scaling and stochastic universal sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "evodyn/ga/selection.hpp"

namespace evodyn::ga {
namespace {

TEST(SigmaScaling, SumsToThePopulationAndGivesNothingBeyondTheBaseline) {
  Rng rng(3);
  for (int draw = 0; draw < 200; ++draw) {
    const std::size_t n = 2 + rng.below(60);
    std::vector<double> errors(n), expected(n);
    for (double& e : errors) e = std::exp(4.0 * rng.normal());  // skewed, like squared distances
    const double s = draw % 2 ? 2.0 : 0.5;
    sigma_scaled_expectations(errors, s, expected);

    const double mean = std::accumulate(errors.begin(), errors.end(), 0.0) / n;
    double sq = 0.0;
    for (double e : errors) sq += (e - mean) * (e - mean);
    const double baseline = mean + s * std::sqrt(sq / (n - 1));
    EXPECT_NEAR(std::accumulate(expected.begin(), expected.end(), 0.0), static_cast<double>(n), 1e-9);
    for (std::size_t i = 0; i < n; ++i) {
      if (errors[i] >= baseline) EXPECT_EQ(expected[i], 0.0);
      else EXPECT_GT(expected[i], 0.0);
      // Proportional to the distance below the baseline (a lower error never gets less).
      for (std::size_t j = 0; j < n; ++j)
        if (errors[i] < errors[j]) EXPECT_GE(expected[i], expected[j]);
    }
  }
}

TEST(SigmaScaling, MatchesAHandComputedCase) {
  // mean 2, sample std 1, s = 1: baseline 3, so F - f = 2, 1, 0.
  const std::vector<double> errors{1.0, 2.0, 3.0};
  std::vector<double> expected(3);
  sigma_scaled_expectations(errors, 1.0, expected);
  EXPECT_DOUBLE_EQ(expected[0], 2.0);
  EXPECT_DOUBLE_EQ(expected[1], 1.0);
  EXPECT_DOUBLE_EQ(expected[2], 0.0);
}

TEST(SigmaScaling, EqualErrorsGiveEqualExpectations) {
  const std::vector<double> errors(7, 42.0);
  std::vector<double> expected(7);
  sigma_scaled_expectations(errors, 2.0, expected);
  for (double e : expected) EXPECT_EQ(e, 1.0);
}

TEST(StochasticUniversalSampling, GivesEveryoneTheFloorOrCeilingOfItsExpectation) {
  Rng rng(11);
  for (int draw = 0; draw < 2000; ++draw) {
    const std::size_t n = 2 + rng.below(100);
    std::vector<double> errors(n), expected(n);
    for (double& e : errors) e = rng.uniform(0.0, 100.0);
    sigma_scaled_expectations(errors, 2.0, expected);
    std::vector<std::size_t> pool(n);
    stochastic_universal_sampling(expected, rng, pool);
    std::vector<std::size_t> copies(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_LT(pool[i], n);
      if (i > 0) ASSERT_LE(pool[i - 1], pool[i]) << "SUS fills the pool in population order";
      ++copies[pool[i]];
    }
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_GE(static_cast<double>(copies[i]), std::floor(expected[i] - 1e-9)) << i;
      ASSERT_LE(static_cast<double>(copies[i]), std::ceil(expected[i] + 1e-9)) << i;
    }
  }
}

TEST(StochasticUniversalSampling, IsUnbiasedOverManySpins) {
  const std::vector<double> expected{0.3, 1.7, 0.5, 1.5};
  std::vector<double> mean_copies(4, 0.0);
  std::vector<std::size_t> pool(4);
  Rng rng(5);
  const int spins = 40000;
  for (int s = 0; s < spins; ++s) {
    stochastic_universal_sampling(expected, rng, pool);
    for (std::size_t i : pool) mean_copies[i] += 1.0 / spins;
  }
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(mean_copies[i], expected[i], 0.01) << i;
}

TEST(Shuffle, IsAPermutationAndEveryPositionIsEquallyLikely) {
  Rng rng(8);
  const std::size_t n = 5;
  std::vector<std::vector<int>> where(n, std::vector<int>(n, 0));
  const int rounds = 50000;
  for (int r = 0; r < rounds; ++r) {
    std::vector<std::size_t> items(n);
    std::iota(items.begin(), items.end(), std::size_t{0});
    shuffle(items, rng);
    std::vector<std::size_t> sorted = items;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i);
    for (std::size_t pos = 0; pos < n; ++pos) ++where[items[pos]][pos];
  }
  // Each count ~ Binomial(rounds, 1/5): std ~ 89; allow 5 std.
  for (const auto& row : where)
    for (int c : row) EXPECT_NEAR(c, rounds / 5.0, 450.0);
}

}  // namespace
}  // namespace evodyn::ga
