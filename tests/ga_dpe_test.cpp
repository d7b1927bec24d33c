// Dynamic Parameter Encoding: the decision, the interval and the re-mapping of
// genomes, alone and inside the GA's generation cycle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "evodyn/ga/genetic_algorithm.hpp"
#include "evodyn/ga/dpe.hpp"

namespace evodyn {
namespace {

using ga::DpeCounts;

TEST(DpeDecision, ZoomsWhereThePopulationHasLeft) {
  const double few = 50.0;
  EXPECT_EQ(ga::dpe_decision({250, 250, 250}, few), 0);
  EXPECT_EQ(ga::dpe_decision({49, 451, 250}, few), 'L');
  EXPECT_EQ(ga::dpe_decision({451, 49, 250}, few), 'U');
  EXPECT_EQ(ga::dpe_decision({250, 250, 49}, few), 'M');
  // The middle wins only when its outer quarters are emptier than the minority half.
  EXPECT_EQ(ga::dpe_decision({30, 470, 40}, few), 'L');
  EXPECT_EQ(ga::dpe_decision({30, 470, 20}, few), 'M');
  EXPECT_EQ(ga::dpe_decision({470, 30, 20}, few), 'M');
}

TEST(DpeDecision, GAucsdTruncatesTheCountsAndTakesTopZeroFromTopOne) {
  const DpeCounts c = ga::truncated_dpe_counts({48.9, 451.1, 250.7}, 500);
  EXPECT_EQ(c.top_one, 48.0);
  EXPECT_EQ(c.top_zero, 453.0);  // 500 - 48 + 1
  EXPECT_EQ(c.second_zero, 250.0);
  // GAucsd's few for population 500 and threshold 0.9: (1 - 0.9) * 500 = 49.999..., truncated.
  const double few = std::trunc((1.0 - 0.9) * 500);
  EXPECT_EQ(few, 49.0);
  // 48.9 holders of the top bit zoom into the lower half; 48.9 holders of top bit 0 do not
  // zoom into the upper (500 - 451 + 1 = 50), though real counts treat the two alike.
  EXPECT_EQ(ga::dpe_decision(ga::truncated_dpe_counts({48.9, 451.1, 250}, 500), few), 'L');
  EXPECT_EQ(ga::dpe_decision(ga::truncated_dpe_counts({451.1, 48.9, 250}, 500), few), 0);
  EXPECT_EQ(ga::dpe_decision({451.1, 48.9, 250}, (1.0 - 0.9) * 500), 'U');
  EXPECT_EQ(ga::dpe_decision(ga::truncated_dpe_counts({453.0, 47.0, 250}, 500), few), 'U');
  // The middle wins against the truncated minority: 47.9 -> 47 < 48 (the lower half's 48.2 -> 48).
  EXPECT_EQ(ga::dpe_decision(ga::truncated_dpe_counts({48.2, 451.8, 47.9}, 500), few), 'M');
}

TEST(DpeSmoothing, IsAnExponentialAverageWithTheTimeConstantInGenerations) {
  DpeCounts smoothed{250, 250, 250};
  ga::smooth_dpe_counts(smoothed, {0, 500, 100}, 25.0);
  EXPECT_DOUBLE_EQ(smoothed.top_one, 250 * 0.96);
  EXPECT_DOUBLE_EQ(smoothed.top_zero, 250 * 0.96 + 20);
  EXPECT_DOUBLE_EQ(smoothed.second_zero, 250 * 0.96 + 4);
}

TEST(DpeCounting, CountsTopOnesTopZerosAndSecondZerosOfOneParameter) {
  // Two 3-bit parameters; parameter 1 holds bits 3..5.
  const std::vector<Bits> population{{0, 0, 0, 1, 0, 0}, {0, 0, 0, 1, 1, 0}, {1, 1, 1, 0, 0, 1}};
  const DpeCounts c = ga::count_dpe_bits(population, 1, 3);
  EXPECT_EQ(c.top_one, 2.0);
  EXPECT_EQ(c.top_zero, 1.0);
  EXPECT_EQ(c.second_zero, 2.0);
}

TEST(DpeZoomInterval, HalvesTheInterval) {
  const Interval w{-16.0, 16.0};
  EXPECT_EQ(ga::zoom_interval(w, 'L').lo, -16.0);
  EXPECT_EQ(ga::zoom_interval(w, 'L').hi, 0.0);
  EXPECT_EQ(ga::zoom_interval(w, 'U').lo, 0.0);
  EXPECT_EQ(ga::zoom_interval(w, 'U').hi, 16.0);
  EXPECT_EQ(ga::zoom_interval(w, 'M').lo, -8.0);
  EXPECT_EQ(ga::zoom_interval(w, 'M').hi, 8.0);
}

// The zoom of parameter `param` with its random new low bit forced to `low`
// (tries seeds until the generator draws it).
Bits zoom_with_low_bit(const Bits& before, std::size_t param, int bits, char half, int low) {
  const std::size_t last = (param + 1) * static_cast<std::size_t>(bits) - 1;
  for (std::uint64_t seed = 1;; ++seed) {
    Bits genome = before;
    Rng rng(seed);
    ga::zoom_genome(genome, param, bits, half, rng);
    if (genome[last] == low) return genome;
  }
}

// Parameter 1 of two 4-bit parameters, so the zoom must leave its neighbour alone.
Bits zoomed(const Bits& before, char half, int low) { return zoom_with_low_bit(before, 1, 4, half, low); }

TEST(DpeZoomGenome, RemapsTheGrayBitsOfHandBuiltGenomes) {
  // Lower: Gray 0110 (level 4) -> 110r (levels 8, 9: 4 of 16 on the old scale, 8-9 of 16 on the half).
  EXPECT_EQ(zoomed({1, 0, 1, 1, 0, 1, 1, 0}, 'L', 0), (Bits{1, 0, 1, 1, 1, 1, 0, 0}));
  EXPECT_EQ(zoomed({1, 0, 1, 1, 0, 1, 1, 0}, 'L', 1), (Bits{1, 0, 1, 1, 1, 1, 0, 1}));
  // Upper: Gray 1101 (level 9) -> drop 1, 101 -> invert the new top -> 001r (levels 2, 3).
  EXPECT_EQ(zoomed({0, 1, 0, 0, 1, 1, 0, 1}, 'U', 1), (Bits{0, 1, 0, 0, 0, 0, 1, 1}));
  // Middle: Gray 0110 (level 4) keeps its top bit, drops the second, inverts the third -> 000r (levels 0, 1).
  EXPECT_EQ(zoomed({0, 0, 0, 0, 0, 1, 1, 0}, 'M', 1), (Bits{0, 0, 0, 0, 0, 0, 0, 1}));
  // Middle: Gray 1110 (level 11) -> 1 [drop 1] inv(1)=0 0 r -> 100r (levels 7, 6).
  EXPECT_EQ(zoomed({0, 0, 0, 0, 1, 1, 1, 0}, 'M', 0), (Bits{0, 0, 0, 0, 1, 0, 0, 0}));
}

TEST(DpeZoomGenome, OnTheInclusiveGridGenomesInsideTheNewIntervalKeepTheirValueToWithinOneNewStep) {
  for (int bits = 2; bits <= 8; ++bits) {
    const std::uint32_t levels = 1u << bits;
    for (char half : {'L', 'U', 'M'}) {
      Encoding encoding({{"w", ParamKind::Weight}}, bits, KindRanges{}, Grid::Inclusive);
      const Interval after = ga::zoom_interval(encoding.intervals()[0], half);
      Encoding zoomed_encoding = encoding;
      zoomed_encoding.intervals()[0] = after;
      const double new_step = (after.hi - after.lo) / (levels - 1);
      const std::uint32_t first = half == 'L' ? 0 : half == 'U' ? levels / 2 : levels / 4;
      Rng rng(bits);
      std::size_t inside = 0;
      for (std::uint32_t v = 0; v < levels; ++v) {
        Bits genome(bits);
        encoding.set_level(genome, 0, v);
        const double before = encoding.value(genome, 0);
        ga::zoom_genome(genome, 0, bits, half, rng);
        if (v >= first && v < first + levels / 2) {
          ++inside;
          EXPECT_LE(std::abs(zoomed_encoding.value(genome, 0) - before), new_step * (1 + 1e-12))
              << bits << " bits, half " << half << ", level " << v;
        }
      }
      EXPECT_EQ(inside, levels / 2);
    }
  }
}

TEST(DpeZoomGenome, OnGAucsdsGridGenomesInsideTheNewIntervalKeepTheirValueExactly) {
  // Weights [-16, 16] and time constants [0.5, 5]: every grid value is exact in binary, so
  // "the same value" is equality. The new low bit, drawn at random, can only add one new step.
  const KindRanges ranges;
  for (ParamKind kind : {ParamKind::Weight, ParamKind::TimeConstant})
    for (int bits = 2; bits <= 8; ++bits) {
      const std::uint32_t levels = 1u << bits;
      for (char half : {'L', 'U', 'M'}) {
        const Encoding encoding({{"p", kind}}, bits, ranges, Grid::GAucsd);
        Encoding zoomed_encoding = encoding;
        zoomed_encoding.intervals()[0] = ga::zoom_interval(encoding.intervals()[0], half);
        const std::uint32_t first = half == 'L' ? 0 : half == 'U' ? levels / 2 : levels / 4;
        for (std::uint32_t v = first; v < first + levels / 2; ++v)
          for (int low = 0; low < 2; ++low) {
            Bits genome(bits);
            encoding.set_level(genome, 0, v);
            const Bits after = zoom_with_low_bit(genome, 0, bits, half, low);
            const std::uint32_t level = zoomed_encoding.level(after, 0);
            Bits kept = after;
            zoomed_encoding.set_level(kept, 0, level & ~1u);
            EXPECT_EQ(zoomed_encoding.value(kept, 0), encoding.value(genome, 0))
                << to_string(kind) << ", " << bits << " bits, half " << half << ", level " << v;
          }
      }
    }
}

TEST(DpeZoomGenome, OnTheInclusiveGridTheUpperAndMiddleHalvesMoveEveryValue) {
  // Their halves start at lo + w/2 and lo + w/4, which are no grid points of 15 steps.
  const Encoding encoding({{"w", ParamKind::Weight}}, 4, KindRanges{}, Grid::Inclusive);
  for (char half : {'U', 'M'}) {
    Encoding zoomed_encoding = encoding;
    zoomed_encoding.intervals()[0] = ga::zoom_interval(encoding.intervals()[0], half);
    const std::uint32_t first = half == 'U' ? 8 : 4;
    for (std::uint32_t v = first; v < first + 8; ++v) {
      Bits genome(4);
      encoding.set_level(genome, 0, v);
      Bits kept = zoom_with_low_bit(genome, 0, 4, half, 0);
      zoomed_encoding.set_level(kept, 0, zoomed_encoding.level(kept, 0) & ~1u);
      EXPECT_NE(zoomed_encoding.value(kept, 0), encoding.value(genome, 0)) << half << " level " << v;
    }
  }
}

TEST(DpeZoomGenome, EveryNewLevelIsReachableFromTheOldHalf) {
  // The old half has 2^(b-1) levels, each with two choices of the new low bit: together
  // they must cover all 2^b levels of the zoomed interval exactly once.
  const int bits = 5;
  const std::uint32_t levels = 1u << bits;
  Encoding encoding({{"w", ParamKind::Weight}}, bits, KindRanges{}, Grid::GAucsd);
  for (char half : {'L', 'U', 'M'}) {
    const std::uint32_t first = half == 'L' ? 0 : half == 'U' ? levels / 2 : levels / 4;
    std::vector<int> hits(levels, 0);
    for (std::uint32_t v = first; v < first + levels / 2; ++v)
      for (int low = 0; low < 2; ++low) {
        Bits genome(bits);
        encoding.set_level(genome, 0, v);
        hits[encoding.level(zoom_with_low_bit(genome, 0, bits, half, low), 0)]++;
      }
    for (std::uint32_t v = 0; v < levels; ++v) EXPECT_EQ(hits[v], 1) << half << " level " << v;
  }
}

// A population held fixed (selection only, equal errors: SUS picks everyone once)
// whose parameter 0 sits in one region, with everything else random.
struct FrozenPopulation {
  GeneticAlgorithm ga;
  FrozenPopulation(std::uint32_t first_level, std::uint32_t level_count, DpeCounting counting = DpeCounting::Integer)
      : ga(settings(counting), Encoding({{"a", ParamKind::Weight}, {"b", ParamKind::Weight}}, 4, KindRanges{}, Grid::GAucsd),
           17) {
    nlohmann::json state = ga.save_state();
    Rng rng(99);
    for (auto& genome : state["population"]) {
      Bits bits(8);
      ga.encoding().set_level(bits, 0, first_level + static_cast<std::uint32_t>(rng.below(level_count)));
      ga.encoding().set_level(bits, 1, static_cast<std::uint32_t>(rng.below(16)));
      std::string s;
      for (auto b : bits) s += b ? '1' : '0';
      genome = s;
    }
    ga.restore_state(state);
  }
  static GaSettings settings(DpeCounting counting) {
    GaSettings s;
    s.dpe_counts = counting;
    s.population_size = 500;
    s.mode = SearchMode::SelectionOnly;
    s.elitism = false;
    s.evaluate_all = false;
    s.dpe_time_constant = 25.0;
    s.convergence_threshold = 0.9;
    return s;
  }
  // Runs generations with equal errors until the first zoom; returns it. `before` keeps
  // the population and encoding the zooming generation started from.
  std::vector<DpeZoom> run_until_zoom(int max_generations) {
    for (int g = 0; g < max_generations; ++g) {
      const auto indices = ga.needs_evaluation();
      const std::vector<double> errors(indices.size(), 1.0);
      ga.record(indices, errors, 0);
      before = {ga.population(), ga.encoding()};
      auto zooms = ga.advance();
      if (!zooms.empty()) return zooms;
    }
    return {};
  }
  // Parameter 0's values in the population, sorted; `low_bit_cleared` reads each genome as if
  // DPE's random new lowest bit had come out 0 (the new bit only refines the old value).
  static std::vector<double> values(const std::vector<Bits>& population, const Encoding& encoding,
                                    bool low_bit_cleared) {
    std::vector<double> out;
    for (Bits genome : population) {
      if (low_bit_cleared) encoding.set_level(genome, 0, encoding.level(genome, 0) & ~1u);
      out.push_back(encoding.value(genome, 0));
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  std::pair<std::vector<Bits>, Encoding> before;
};

struct ZoomCase {
  std::uint32_t first_level, level_count;
  char half;
  double lo, hi;
  DpeCounting counting;
  std::int64_t generation;
};

class DpeInTheGa : public ::testing::TestWithParam<ZoomCase> {};

TEST_P(DpeInTheGa, ZoomsAfterTheSmoothedCountFallsBelowFewAndRemapsEveryone) {
  const ZoomCase c = GetParam();
  FrozenPopulation frozen(c.first_level, c.level_count, c.counting);
  const auto zooms = frozen.run_until_zoom(100);
  ASSERT_EQ(zooms.size(), 1u);
  // Counts start at popsize / 2 = 250 and decay by 1 - 1/25 per generation when nobody
  // holds the bit: 250 * 0.96^k is below few = 49.99... first at k = 40 (48.8). GAucsd
  // truncates few to 49 and reads the top-zero count as 500 - trunc(top-one) + 1, which
  // falls below 49 only at k = 41 (top-one 453.1): its upper half zooms a generation later.
  EXPECT_EQ(zooms[0].generation, c.generation);
  EXPECT_EQ(zooms[0].parameter, 0u);
  EXPECT_EQ(zooms[0].name, "a");
  EXPECT_EQ(zooms[0].half, c.half);
  EXPECT_EQ(zooms[0].before.lo, -16.0);
  EXPECT_EQ(zooms[0].before.hi, 16.0);
  EXPECT_EQ(zooms[0].after.lo, c.lo);
  EXPECT_EQ(zooms[0].after.hi, c.hi);
  EXPECT_EQ(frozen.ga.encoding().intervals()[0].lo, c.lo);
  EXPECT_EQ(frozen.ga.encoding().intervals()[1].lo, -16.0);
  // Everyone was re-mapped, so everyone needs a new evaluation (no option 'a' here).
  EXPECT_EQ(frozen.ga.needs_evaluation().size(), 500u);
  // The old region's 2^3 levels now spread over all 16 levels of the new interval.
  std::vector<int> used(16, 0);
  for (const Bits& genome : frozen.ga.population()) used[frozen.ga.encoding().level(genome, 0)] = 1;
  EXPECT_EQ(std::count(used.begin(), used.end(), 1), 16);
  // On GAucsd's grid the half kept is exactly the old region, so every genome keeps its value
  // up to the new bit (selection alone only reorders the population).
  EXPECT_EQ(FrozenPopulation::values(frozen.ga.population(), frozen.ga.encoding(), true),
            FrozenPopulation::values(frozen.before.first, frozen.before.second, false));
}

INSTANTIATE_TEST_SUITE_P(
    Halves, DpeInTheGa,
    ::testing::Values(ZoomCase{0, 8, 'L', -16.0, 0.0, DpeCounting::Integer, 40},
                    ZoomCase{8, 8, 'U', 0.0, 16.0, DpeCounting::Integer, 41},
                    ZoomCase{4, 8, 'M', -8.0, 8.0, DpeCounting::Integer, 40},
                    ZoomCase{0, 8, 'L', -16.0, 0.0, DpeCounting::Real, 40},
                    ZoomCase{8, 8, 'U', 0.0, 16.0, DpeCounting::Real, 40},
                    ZoomCase{4, 8, 'M', -8.0, 8.0, DpeCounting::Real, 40}));

TEST(DpeInTheGaNoZoom, AnEvenlySpreadPopulationNeverZooms) {
  FrozenPopulation frozen(0, 16);
  EXPECT_TRUE(frozen.run_until_zoom(150).empty());
}

}  // namespace
}  // namespace evodyn
