// Two-point crossover, mutation and the convergence statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "evodyn/ga/convergence.hpp"
#include "evodyn/ga/operators.hpp"

namespace evodyn::ga {
namespace {

Bits random_genome(std::size_t n, Rng& rng) {
  Bits b(n);
  randomize(b, rng);
  return b;
}

TEST(TwoPointCrossover, KeepsTheAllelesAtEveryLocusOfThePair) {
  Rng rng(1);
  for (int draw = 0; draw < 5000; ++draw) {
    const std::size_t n = 2 + rng.below(40);
    Bits a = random_genome(n, rng), b = random_genome(n, rng);
    const Bits a0 = a, b0 = b;
    const bool changed = two_point_crossover(a, b, rng);
    std::size_t switches = 0;
    bool any_difference = false;
    for (std::size_t k = 0; k < n; ++k) {
      const bool swapped = a[k] == b0[k] && b[k] == a0[k] && a0[k] != b0[k];
      const bool kept = a[k] == a0[k] && b[k] == b0[k];
      ASSERT_TRUE(swapped || kept) << "locus " << k << " lost an allele";
      any_difference |= a[k] != a0[k];
      // Where parents differ, a child takes its genes from a changes at most twice
      // along the string (two cut points give one contiguous swapped segment).
      if (k > 0 && a0[k] != b0[k]) {
        std::size_t j = k;
        while (j > 0 && a0[j - 1] == b0[j - 1]) --j;
        if (j > 0 && (a[k] == a0[k]) != (a[j - 1] == a0[j - 1])) ++switches;
      }
    }
    EXPECT_LE(switches, 2u);
    EXPECT_EQ(changed, any_difference);
  }
}

TEST(TwoPointCrossover, SwapsOneContiguousSegmentOfComplementaryParents) {
  Rng rng(2);
  std::size_t segment_lengths = 0;
  const int draws = 20000;
  const std::size_t n = 20;
  for (int draw = 0; draw < draws; ++draw) {
    Bits a(n, 0), b(n, 1);
    two_point_crossover(a, b, rng);
    std::size_t first = n, last = 0, ones = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (a[k]) { first = std::min(first, k); last = k; ++ones; }
    if (ones) ASSERT_EQ(last - first + 1, ones) << "the swapped loci are not contiguous";
    segment_lengths += ones;
  }
  // Cut points: two distinct of n + 1 gaps; E|i - j| = (n + 2) / 3.
  EXPECT_NEAR(static_cast<double>(segment_lengths) / draws, (n + 2) / 3.0, 0.1);
}

TEST(Mutation, FlipsBitsAtTheConfiguredRate) {
  for (double rate : {0.0002, 0.008, 0.08, 0.5}) {
    Rng rng(7);
    std::vector<Bits> population(500, Bits(200, 0));
    std::vector<std::uint8_t> changed(500, 0);
    double flips = 0.0;
    const int generations = 20;
    for (int g = 0; g < generations; ++g) flips += static_cast<double>(mutate(population, rate, rng, changed));
    double ones = 0.0;
    std::size_t hit = 0;
    for (std::size_t i = 0; i < population.size(); ++i) {
      bool differs = false;
      for (auto b : population[i]) { ones += b; differs |= b != 0; }
      // A genome flipped an even number of times at one locus may look untouched; never the reverse.
      if (differs) EXPECT_TRUE(changed[i]);
      hit += changed[i];
    }
    const double trials = 500.0 * 200.0 * generations;
    const double sigma = std::sqrt(trials * rate * (1 - rate));
    EXPECT_NEAR(flips, trials * rate, 4 * sigma) << "rate " << rate;
    const double expect_hit = 500.0 * (1.0 - std::pow(1.0 - rate, 200.0 * generations));
    EXPECT_NEAR(static_cast<double>(hit), expect_hit, 4 * std::sqrt(500.0 * 0.25) + 1.0) << "rate " << rate;
    // A locus flipped G times independently ends at 1 with probability (1 - (1 - 2p)^G) / 2.
    const double p_one = 0.5 * (1.0 - std::pow(1.0 - 2.0 * rate, generations));
    const double per_locus = 500.0 * 200.0;
    EXPECT_NEAR(ones, per_locus * p_one, 4 * std::sqrt(per_locus * p_one * (1 - p_one)) + 1.0) << "rate " << rate;
  }
}

TEST(Mutation, HitsEveryLocusAlikeIncludingTheLastOfEachGenome) {
  Rng rng(9);
  const std::size_t length = 10;
  std::vector<Bits> population(1000, Bits(length, 0));
  std::vector<std::uint8_t> changed(1000, 0);
  std::vector<double> per_locus(length, 0.0);
  for (int g = 0; g < 50; ++g) {
    for (auto& genome : population) std::fill(genome.begin(), genome.end(), 0);
    mutate(population, 0.01, rng, changed);
    for (const auto& genome : population)
      for (std::size_t k = 0; k < length; ++k) per_locus[k] += genome[k];
  }
  // 50,000 chances per locus at 1%: mean 500, std ~22.
  for (double c : per_locus) EXPECT_NEAR(c, 500.0, 90.0);
}

TEST(Mutation, RateOneFlipsEverythingAndZeroNothing) {
  Rng rng(4);
  std::vector<Bits> population(3, Bits{0, 1, 0, 1});
  std::vector<std::uint8_t> changed(3, 0);
  EXPECT_EQ(mutate(population, 0.0, rng, changed), 0);
  EXPECT_EQ(population[0], (Bits{0, 1, 0, 1}));
  EXPECT_EQ(mutate(population, 1.0, rng, changed), 12);
  for (const auto& g : population) EXPECT_EQ(g, (Bits{1, 0, 1, 0}));
}

TEST(Crossover, KeepsTheAlleleCountsOfThePopulationAtEveryLocus) {
  Rng rng(6);
  std::vector<Bits> population(100);
  for (auto& g : population) g = random_genome(64, rng);
  std::vector<std::uint32_t> before, after;
  const Convergence c0 = convergence(population, 0.9, before);
  for (std::size_t i = 0; i + 1 < population.size(); i += 2) two_point_crossover(population[i], population[i + 1], rng);
  const Convergence c1 = convergence(population, 0.9, after);
  EXPECT_EQ(before, after);
  EXPECT_EQ(c0.bias, c1.bias);
}

TEST(Convergence, MeasuresMajorityFractionsAndConvergedLoci) {
  // Locus 0: 4 of 4 ones; locus 1: 3 of 4 zeros; locus 2: 2 of 4.
  const std::vector<Bits> population{{1, 0, 1}, {1, 0, 0}, {1, 0, 1}, {1, 1, 0}};
  std::vector<std::uint32_t> scratch;
  const Convergence c = convergence(population, 0.75, scratch);
  EXPECT_DOUBLE_EQ(c.bias, (1.0 + 0.75 + 0.5) / 3.0);
  EXPECT_EQ(c.converged, 2);
  EXPECT_EQ(convergence(population, 0.9, scratch).converged, 1);
}

}  // namespace
}  // namespace evodyn::ga
