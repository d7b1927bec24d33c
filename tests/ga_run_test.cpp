// The GA's generation cycle: budgets and stopping rules, search modes, elitism,
// the generation gap, save/restore, and real optimisation on De Jong's F1.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>

#include "evodyn/base/error.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"
#include "evodyn/ga/reports.hpp"
#include "support/experiments.hpp"

namespace evodyn {
namespace {

using ErrorOf = std::function<double(const Bits&, Rng&)>;

double ones(const Bits& bits, Rng&) { return static_cast<double>(std::count(bits.begin(), bits.end(), 1)); }
double noisy_ones(const Bits& bits, Rng& rng) { Rng r = rng; return ones(bits, r) + r.normal(); }

Encoding weights(std::size_t count, int bits = 4) {
  std::vector<ParamSpec> params;
  for (std::size_t i = 0; i < count; ++i) params.push_back({"w" + std::to_string(i), ParamKind::Weight});
  return Encoding(params, bits, KindRanges{}, Grid::GAucsd);
}

// Evaluates what the GA asks for, with each genome's own random stream.
void evaluate(GeneticAlgorithm& ga, const ErrorOf& error_of, std::uint64_t seed) {
  const auto indices = ga.needs_evaluation();
  std::vector<double> errors;
  for (std::size_t i : indices) {
    Rng rng(stream_seed(seed, static_cast<std::uint64_t>(ga.generation()), i));
    errors.push_back(error_of(ga.population()[i], rng));
  }
  ga.record(indices, errors, 0);
}

// Runs to a stop; returns the number of generations evaluated.
int run(GeneticAlgorithm& ga, const ErrorOf& error_of, std::uint64_t seed) {
  for (int generations = 1;; ++generations) {
    evaluate(ga, error_of, seed);
    if (ga.finished()) return generations;
    ga.advance();
  }
}

GaSettings small_settings() {
  GaSettings s;
  s.population_size = 60;
  s.total_trials = 60 * 30;
  s.mutation_rate = 0.01;
  s.dpe_time_constant = 2.0;  // so that zooms happen within a short run
  return s;
}

TEST(GaRun, GAucsdSpendsThePaperBudgetAtTheFirstReportPastIt) {
  GaSettings s;  // the Appendix: 48,000 trials, population 500, options cela
  s.maximum_bias = 1.0;
  GeneticAlgorithm ga(s, weights(24), 1);
  // GAucsd's default reports for 48,000 trials come every 1,300; the first at or past the
  // budget, at 48,100, falls due at the boundary of 48,500 trials: 97 generations.
  EXPECT_EQ(ga.settings().report_interval, 1300);
  EXPECT_EQ(run(ga, noisy_ones, 1), 97);
  EXPECT_EQ(ga.trials(), 48500);
  EXPECT_NE(ga.stop_reason().find("trial budget"), std::string::npos) << ga.stop_reason();
}

TEST(GaRun, CheckedEveryGenerationThePaperBudgetIsExactlyNinetySixGenerationsOfFiveHundred) {
  GaSettings s;
  s.maximum_bias = 1.0;
  s.stop_check = StopCheck::Generation;
  GeneticAlgorithm ga(s, weights(24), 1);
  EXPECT_EQ(run(ga, noisy_ones, 1), 96);
  EXPECT_EQ(ga.trials(), 48000);
  EXPECT_EQ(ga.stats().generation, 95);
  EXPECT_NE(ga.stop_reason().find("trial budget"), std::string::npos) << ga.stop_reason();
}

TEST(GaRun, GAucsdsDefaultReportIntervalIsTheRoundedSquareOfTheBudgetsCubeRoot) {
  EXPECT_EQ(ga::default_report_interval(48000), 1300);   // 36^2 = 1296
  EXPECT_EQ(ga::default_report_interval(100000), 2100);  // 46^2 = 2116
  EXPECT_EQ(ga::default_report_interval(80000), 1800);   // 43^2 = 1849
  EXPECT_EQ(ga::default_report_interval(10000), 480);    // 22^2 = 484
  EXPECT_EQ(ga::default_report_interval(600), 64);       // 8^2, two digits already
}

TEST(GaRun, StatisticsDescribeTheRecordedGeneration) {
  GeneticAlgorithm ga(small_settings(), weights(6), 3);
  evaluate(ga, ones, 3);
  const auto& pop = ga.population();
  double best = 1e9, mean = 0.0;
  for (const auto& g : pop) {
    Rng unused;
    best = std::min(best, ones(g, unused));
    mean += ones(g, unused) / pop.size();
  }
  EXPECT_EQ(ga.stats().best, best);
  EXPECT_NEAR(ga.stats().mean, mean, 1e-12);
  EXPECT_EQ(ga.stats().evaluated, 60);
  EXPECT_EQ(ga.stats().trials, 60);
  EXPECT_EQ(ga.best_ever().error, best);
  EXPECT_EQ(ga.saved_structures().front().error, best);
  EXPECT_GT(ga.stats().bias, 0.5);
  EXPECT_LT(ga.stats().bias, 0.7);
}

TEST(GaRun, SavedStructuresAreTheBestDistinctGenomesEver) {
  GaSettings s = small_settings();
  s.structures_saved = 7;
  GeneticAlgorithm ga(s, weights(6), 5);
  std::vector<std::pair<double, Bits>> all;
  for (int g = 0; g < 10; ++g) {
    evaluate(ga, ones, 5);
    Rng unused;
    for (const auto& genome : ga.population()) all.emplace_back(ones(genome, unused), genome);
    ga.advance();
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  const auto& saved = ga.saved_structures();
  ASSERT_EQ(saved.size(), 7u);
  std::set<std::vector<double>> distinct;
  for (std::size_t k = 0; k < saved.size(); ++k) {
    EXPECT_EQ(saved[k].error, all[k].first) << k;
    distinct.insert(saved[k].parameters);
    if (k) EXPECT_LE(saved[k - 1].error, saved[k].error);
  }
  EXPECT_EQ(distinct.size(), 7u);
}

TEST(GaRun, SelectionOnlyNeverCreatesANewBitString) {
  GaSettings s = small_settings();
  s.mode = SearchMode::SelectionOnly;
  s.dpe = false;  // a zoom re-maps genomes, which would create strings
  s.convergence_stats = false;
  GeneticAlgorithm ga(s, weights(6), 7);
  const std::set<Bits> initial(ga.population().begin(), ga.population().end());
  for (int g = 0; g < 25; ++g) {
    evaluate(ga, noisy_ones, 7);
    ga.advance();
    for (const auto& genome : ga.population()) ASSERT_TRUE(initial.count(genome)) << "generation " << g;
  }
}

TEST(GaRun, RandomSamplingInheritsNothingFromEarlierGenerations) {
  GaSettings s = small_settings();
  s.mode = SearchMode::RandomSampling;
  GeneticAlgorithm by_ones(s, weights(8), 9), by_zeros(s, weights(8), 9);
  auto zeros = [](const Bits& b, Rng& r) { return 32.0 - ones(b, r); };
  for (int g = 0; g < 15; ++g) {
    const std::set<Bits> previous(by_ones.population().begin(), by_ones.population().end());
    evaluate(by_ones, ones, 9);
    evaluate(by_zeros, zeros, 9);
    by_ones.advance();
    by_zeros.advance();
    // Opposite errors, same populations: nothing was selected.
    ASSERT_EQ(by_ones.population(), by_zeros.population());
    int repeated = 0;
    for (const auto& genome : by_ones.population()) repeated += previous.count(genome);
    EXPECT_EQ(repeated, 0);
  }
  EXPECT_EQ(by_ones.stats().dpe_zooms, 0);
}

TEST(GaRun, ElitismKeepsThePreviousBest) {
  GaSettings s = small_settings();
  s.mutation_rate = 0.1;  // destroys almost every genome
  s.dpe = false;
  GeneticAlgorithm ga(s, weights(8), 11);
  for (int g = 0; g < 20; ++g) {
    evaluate(ga, ones, 11);
    const auto& pop = ga.population();
    Rng unused;
    const Bits best = *std::min_element(pop.begin(), pop.end(), [&](const Bits& a, const Bits& b) {
      return ones(a, unused) < ones(b, unused);
    });
    ga.advance();
    EXPECT_NE(std::find(ga.population().begin(), ga.population().end(), best), ga.population().end());
  }
}

TEST(GaRun, TheLostEliteReplacesTheLastMemberAsInGAucsd) {
  // Mutation 0.1 on 32 bits loses the previous best almost every generation, so elitism
  // puts it back: always into the last slot, or into a random one.
  auto last_slot_hits = [](EliteSlot slot) {
    GaSettings s = small_settings();
    s.mutation_rate = 0.1;
    s.dpe = false;
    s.elite_slot = slot;
    GeneticAlgorithm ga(s, weights(8), 11);
    int hits = 0;
    for (int g = 0; g < 20; ++g) {
      evaluate(ga, ones, 11);
      const auto& pop = ga.population();
      Rng unused;
      const Bits best = *std::min_element(pop.begin(), pop.end(), [&](const Bits& a, const Bits& b) {
        return ones(a, unused) < ones(b, unused);
      });
      ga.advance();
      hits += ga.population().back() == best;
    }
    return hits;
  };
  EXPECT_GE(last_slot_hits(EliteSlot::Last), 18);
  EXPECT_LE(last_slot_hits(EliteSlot::Random), 3);
}

TEST(GaRun, AGenerationGapCarriesTheRestOverUnchanged) {
  GaSettings s = small_settings();
  s.generation_gap = 0.5;
  s.evaluate_all = false;
  s.dpe = false;
  s.mutation_rate = 0.05;
  GeneticAlgorithm ga(s, weights(8), 13);
  for (int g = 0; g < 10; ++g) {
    evaluate(ga, ones, 13);
    const std::vector<Bits> before = ga.population();
    ga.advance();
    std::multiset<Bits> old(before.begin(), before.end());
    int carried = 0;
    for (const auto& genome : ga.population())
      if (auto it = old.find(genome); it != old.end()) { ++carried; old.erase(it); }
    EXPECT_GE(carried, 30);
    EXPECT_LE(ga.needs_evaluation().size(), 30u);
  }
}

TEST(GaRun, StopsWhenNothingNewIsEvaluated) {
  GaSettings s = small_settings();
  s.mode = SearchMode::SelectionOnly;
  s.evaluate_all = false;
  s.dpe = false;
  s.max_gens_without_eval = 2;
  GeneticAlgorithm ga(s, weights(6), 15);
  // Generation 0 evaluates everyone; 1 and 2 evaluate nothing.
  EXPECT_EQ(run(ga, ones, 15), 3);
  EXPECT_NE(ga.stop_reason().find("without a new evaluation"), std::string::npos) << ga.stop_reason();
}

TEST(GaRun, StopsAtMaximumBiasOnlyWithConvergenceStatistics) {
  GaSettings s = small_settings();
  s.mode = SearchMode::SelectionOnly;
  s.total_trials = 60 * 200;
  s.dpe = false;
  s.maximum_bias = 0.95;
  GeneticAlgorithm ga(s, weights(6), 17);
  const int generations = run(ga, noisy_ones, 17);
  EXPECT_LT(generations, 200);
  EXPECT_GE(ga.stats().bias, 0.95);
  EXPECT_NE(ga.stop_reason().find("bias"), std::string::npos) << ga.stop_reason();

  s.convergence_stats = false;
  GeneticAlgorithm without_c(s, weights(6), 17);
  EXPECT_EQ(run(without_c, noisy_ones, 17), 200);
}

TEST(GaRun, UnderGAucsdsReportsTheBiasRuleWaitsForAReport) {
  GaSettings s = small_settings();
  s.mode = SearchMode::SelectionOnly;
  s.total_trials = 60 * 200;
  s.dpe = false;
  s.maximum_bias = 0.95;
  s.report_interval = 60 * 7;  // a report every seventh generation
  GeneticAlgorithm reported(s, weights(6), 17);
  const int at_reports = run(reported, noisy_ones, 17);
  EXPECT_NE(reported.stop_reason().find("bias"), std::string::npos) << reported.stop_reason();
  EXPECT_EQ(at_reports % 7, 0) << at_reports;

  s.stop_check = StopCheck::Generation;
  GeneticAlgorithm every(s, weights(6), 17);
  const int at_once = run(every, noisy_ones, 17);
  EXPECT_LT(at_once, at_reports) << "the same run, stopped as soon as the bias was reached";
  EXPECT_GT(at_once, at_reports - 7);
}

TEST(GaRun, StopsAtMaxConvergenceBits) {
  GaSettings s = small_settings();
  s.total_trials = 60 * 200;
  s.maximum_bias = 1.0;
  s.max_convergence = 10;
  GeneticAlgorithm ga(s, weights(6), 19);
  run(ga, noisy_ones, 19);
  EXPECT_GE(ga.stats().converged, 10);
  EXPECT_NE(ga.stop_reason().find("bits converged"), std::string::npos) << ga.stop_reason();
}

TEST(GaRun, ContinuesBitIdenticallyAfterSaveAndRestore) {
  const GaSettings s = small_settings();
  auto down_to_zero = [](const Bits& b, Rng& r) {
    Rng copy = r;
    return ones(b, copy) + 0.1 * copy.normal();
  };
  GeneticAlgorithm straight(s, weights(6), 21);
  for (int g = 0; g < 16; ++g) {
    evaluate(straight, down_to_zero, 21);
    straight.advance();
  }
  GeneticAlgorithm first_half(s, weights(6), 21);
  for (int g = 0; g < 8; ++g) {
    evaluate(first_half, down_to_zero, 21);
    first_half.advance();
  }
  const auto text = first_half.save_state().dump();
  GeneticAlgorithm resumed(s, weights(6), 12345);  // a different seed: the state must carry the RNG
  resumed.restore_state(nlohmann::json::parse(text));
  for (int g = 0; g < 8; ++g) {
    evaluate(resumed, down_to_zero, 21);
    resumed.advance();
  }
  ASSERT_GT(straight.stats().dpe_zooms, 0) << "the run should exercise DPE state";
  EXPECT_EQ(resumed.population(), straight.population());
  EXPECT_EQ(resumed.generation(), straight.generation());
  EXPECT_EQ(resumed.trials(), straight.trials());
  EXPECT_EQ(resumed.save_state(), straight.save_state());
}

TEST(GaRun, RejectsAStateOfAnotherShape) {
  GaSettings s = small_settings();
  GeneticAlgorithm ga(s, weights(6), 1);
  nlohmann::json state = ga.save_state();
  s.population_size = 61;
  GeneticAlgorithm bigger(s, weights(6), 1);
  EXPECT_THROW(bigger.restore_state(state), Error);
  GeneticAlgorithm longer(small_settings(), weights(7), 1);
  EXPECT_THROW(longer.restore_state(state), Error);
  state.erase("rng");
  EXPECT_THROW(ga.restore_state(state), Error);
}

TEST(GaSettings, ReadsTheGaKeysAndRejectsUnknownOptionLetters) {
  Config config = evodyn::testing::defaults("dejong_f1");
  const GaSettings paper = ga_settings(config);
  EXPECT_EQ(paper.population_size, 500);
  EXPECT_EQ(paper.total_trials, 48000);
  EXPECT_EQ(paper.crossover_rate, 0.6);
  EXPECT_EQ(paper.mutation_rate, 0.0002);
  EXPECT_EQ(paper.structures_saved, 49);
  EXPECT_TRUE(paper.convergence_stats && paper.elitism && paper.log && paper.evaluate_all);
  EXPECT_EQ(paper.dpe_time_constant, 25.0);
  EXPECT_EQ(paper.dpe_counts, DpeCounting::Integer);
  EXPECT_EQ(paper.elite_slot, EliteSlot::Last);
  EXPECT_EQ(paper.stop_check, StopCheck::Report);
  EXPECT_EQ(paper.report_interval, 0);
  config.set_from_string("ga.options=ce");
  config.set_from_string("ga.mode=mutation");
  config.set_from_string("ga.dpe_counts=real");
  config.set_from_string("ga.elite_slot=random");
  config.set_from_string("ga.stop_check=generation");
  config.set_from_string("ga.report_interval=700");
  const GaSettings ce = ga_settings(config);
  EXPECT_FALSE(ce.evaluate_all);
  EXPECT_FALSE(ce.log);
  EXPECT_EQ(ce.mode, SearchMode::MutationOnly);
  EXPECT_EQ(ce.dpe_counts, DpeCounting::Real);
  EXPECT_EQ(ce.elite_slot, EliteSlot::Random);
  EXPECT_EQ(ce.stop_check, StopCheck::Generation);
  EXPECT_EQ(ce.report_interval, 700);
  config.set_from_string("ga.options=cex");
  try {
    ga_settings(config);
    FAIL() << "accepted option letter x";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ga.options"), std::string::npos) << e.what();
  }
}

TEST(GaRun, FindsTheMinimumOfDeJongF1WithinTenThousandTrials) {
  const Config config = evodyn::testing::load_config(EVODYN_SOURCE_DIR "/configs/dejong_f1.toml");
  const auto task = evodyn::testing::make_task(config);
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    GeneticAlgorithm ga(ga_settings(config), make_encoding(config, task->parameters()), seed);
    run(ga, [&](const Bits& bits, Rng& rng) { return task->evaluate(ga.encoding().decode(bits), rng); }, seed);
    EXPECT_LE(ga.trials(), 10000 + 49);
    if (ga.best_ever().error <= 1e-2) ++successes;
  }
  EXPECT_GE(successes, 7);
  std::cout << "[ info     ] F1 within 1e-2: " << successes << " of 10 seeds\n";
}

}  // namespace
}  // namespace evodyn
