// The decoding grid (encoding.grid): GAucsd's lo + (hi - lo) * level / 2^n, the inclusive
// grid evodyn used before, what each means for De Jong's functions, and how saved configs
// that predate the key are read.
#include <gtest/gtest.h>


#include "evodyn/base/error.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"
#include "evodyn/eval/task.hpp"
#include "support/experiments.hpp"

namespace evodyn {
namespace {

// The 16 values of a 4-bit parameter of `kind` with the Appendix ranges.
std::vector<double> four_bit_grid(ParamKind kind, Grid grid) {
  const Encoding encoding({{"p", kind}}, 4, KindRanges{}, grid);
  std::vector<double> values;
  for (std::uint32_t level = 0; level < 16; ++level) {
    Bits genome(4);
    encoding.set_level(genome, 0, level);
    values.push_back(encoding.value(genome, 0));
  }
  return values;
}

TEST(GAucsdGrid, FourBitWeightsBiasesAndTimeConstantsTakeTheLowerEndsOfSixteenSteps) {
  const auto weights = four_bit_grid(ParamKind::Weight, Grid::GAucsd);
  const auto biases = four_bit_grid(ParamKind::Threshold, Grid::GAucsd);
  const auto taus = four_bit_grid(ParamKind::TimeConstant, Grid::GAucsd);
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(weights[k], -16.0 + 2.0 * k) << k;
    EXPECT_EQ(biases[k], -4.0 + 0.5 * k) << k;
    EXPECT_EQ(taus[k], 0.5 + 0.28125 * k) << k;
  }
  EXPECT_EQ(weights.back(), 14.0);
  EXPECT_EQ(weights[8], 0.0) << "a zero weight is a grid point";
  EXPECT_EQ(biases.back(), 3.5);
  EXPECT_EQ(taus.back(), 4.71875);
}

TEST(InclusiveGrid, FourBitWeightsReachBothEndsAndMissZero) {
  const auto weights = four_bit_grid(ParamKind::Weight, Grid::Inclusive);
  EXPECT_EQ(weights.front(), -16.0);
  EXPECT_EQ(weights.back(), 16.0);
  EXPECT_NEAR(weights[1], -16.0 + 32.0 / 15.0, 1e-12);
  for (double w : weights) EXPECT_NE(w, 0.0);
}

Config dejong(const std::string& name, int bits, const std::string& grid) {
  Config config = evodyn::testing::load_config(std::string(EVODYN_SOURCE_DIR "/configs/") + name + ".toml");
  config.set("encoding.bits_per_parameter", std::int64_t{bits});
  config.set("encoding.grid", grid);
  return config;
}

struct GridPoint {
  double error, x1, x2;
};

// The best point of F2's 4-bit grid, by enumeration (no DPE: the whole domain).
GridPoint best_f2_grid_point(const std::string& grid) {
  const Config config = dejong("dejong_f2", 4, grid);
  const auto task = evodyn::testing::make_task(config);
  const Encoding encoding = make_encoding(config, task->parameters());
  GridPoint best{1e300, 0, 0};
  Rng unused;
  for (std::uint32_t a = 0; a < 16; ++a)
    for (std::uint32_t b = 0; b < 16; ++b) {
      Bits genome(encoding.bit_count());
      encoding.set_level(genome, 0, a);
      encoding.set_level(genome, 1, b);
      const std::vector<double> x = encoding.decode(genome);
      const double error = task->evaluate(x, unused);
      if (error < best.error) best = {error, x[0], x[1]};
    }
  return best;
}

TEST(GAucsdGrid, DeJongF2AtFourBitsHasItsBestGridPointAtOnePointZeroTwoFour) {
  const GridPoint best = best_f2_grid_point("gaucsd");
  EXPECT_DOUBLE_EQ(best.x1, 1.024);
  EXPECT_DOUBLE_EQ(best.x2, 1.024);
  EXPECT_NEAR(best.error, 0.0609739776, 1e-12);  // 100 (1.024^2 - 1.024)^2 + 0.024^2
}

TEST(InclusiveGrid, DeJongF2AtFourBitsHasABetterPointOffTheDiagonal) {
  // The inclusive grid's steps of 4.096 / 15 land near the valley x2 = x1^2 at (1.2288, 1.5019).
  const GridPoint best = best_f2_grid_point("inclusive");
  EXPECT_NEAR(best.x1, -2.048 + 4.096 * 12 / 15, 1e-12);
  EXPECT_NEAR(best.x2, -2.048 + 4.096 * 13 / 15, 1e-12);
  EXPECT_NEAR(best.error, 0.0588825625, 1e-9);
}

TEST(GAucsdGrid, DeJongF1ReachesZeroAtFourBitsWithDpeAtThePapersSettings) {
  // Zero is level 8 of [-5.12, 5.12] and stays a grid point of every middle zoom.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Config config = dejong("dejong_f1", 4, "gaucsd");
    for (const char* setting : {"ga.population_size=500", "ga.total_trials=48000", "ga.crossover_rate=0.6",
                                "ga.mutation_rate=0.008", "ga.options=cela", "ga.dpe=true"})
      config.set_from_string(setting);
    const auto task = evodyn::testing::make_task(config);
    GeneticAlgorithm ga(ga_settings(config), make_encoding(config, task->parameters()), seed);
    for (;;) {
      const auto indices = ga.needs_evaluation();
      std::vector<double> errors;
      for (std::size_t i : indices) {
        Rng rng(stream_seed(seed, static_cast<std::uint64_t>(ga.generation()), i));
        errors.push_back(task->evaluate(ga.encoding().decode(ga.population()[i]), rng));
      }
      ga.record(indices, errors, 0);
      if (ga.finished()) break;
      ga.advance();
    }
    EXPECT_EQ(ga.best_ever().error, 0.0) << "seed " << seed;
    EXPECT_GT(ga.stats().dpe_zooms, 0) << "seed " << seed;
  }
}

TEST(GridKey, AnUnknownGridIsAnErrorNamingTheKey) {
  Config config = evodyn::testing::defaults("dejong_f1");
  try {
    config.set_from_string("encoding.grid=exclusive");
    FAIL() << "accepted an unknown grid";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("encoding.grid"), std::string::npos) << e.what();
  }
}

TEST(GridKey, ASavedConfigWithoutItWasEvolvedOnTheInclusiveGrid) {
  nlohmann::json saved = evodyn::testing::load_config(EVODYN_SOURCE_DIR "/configs/dejong_f1.toml").to_json();
  EXPECT_EQ(evodyn::testing::config_from_json(saved, "new.json").get_string("encoding.grid"), "gaucsd");
  EXPECT_TRUE(evodyn::testing::config_from_json(saved, "new.json").legacy_keys().empty());
  for (const char* key : {"encoding.grid", "ga.dpe_counts", "ga.elite_slot", "ga.stop_check"}) saved.erase(key);
  const Config old = evodyn::testing::config_from_json(saved, "old.json");
  EXPECT_EQ(old.get_string("encoding.grid"), "inclusive");
  EXPECT_EQ(old.get_string("ga.dpe_counts"), "real");
  EXPECT_EQ(old.get_string("ga.elite_slot"), "random");
  EXPECT_EQ(old.get_string("ga.stop_check"), "generation");
  EXPECT_EQ(old.legacy_keys().size(), 4u);
  const auto task = evodyn::testing::make_task(old);
  EXPECT_EQ(make_encoding(old, task->parameters()).grid(), Grid::Inclusive);
}

}  // namespace
}  // namespace evodyn
