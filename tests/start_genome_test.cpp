// A population started around a saved genome (run.from, `evolve --from`): the genome itself is
// the first member, its copies differ at the flip rate, it decodes on the genome's own DPE
// intervals; a planar walker genome starts a walker3d run; a genome of another architecture,
// bit count or grid is one line naming what differs.
#include <gtest/gtest.h>

#include <string>

#include "evodyn/base/error.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"
#include "evodyn/run/checkpoint.hpp"
#include "evodyn/run/evolution_run.hpp"
#include "evodyn/run/start_genome.hpp"
#include "support/experiments.hpp"
#include "support/genome_files.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

Encoding weights(std::size_t count) {
  std::vector<ParamSpec> specs;
  for (std::size_t p = 0; p < count; ++p) specs.push_back({"w" + std::to_string(p), ParamKind::Weight});
  return Encoding(specs, 4, KindRanges{}, Grid::GAucsd);
}

Bits random_bits(std::size_t length, std::uint64_t seed) {
  Rng rng(seed);
  Bits bits(length);
  for (auto& b : bits) b = rng.bit();
  return bits;
}

TEST(StartAround, TheGenomeIsTheFirstMemberAndItsCopiesDifferAtTheFlipRate) {
  GaSettings settings;
  settings.population_size = 200;
  GeneticAlgorithm ga(settings, weights(50), 9);
  const Bits genome = random_bits(200, 1);
  std::vector<Interval> intervals(50, Interval{-16.0, 16.0});
  intervals[3] = {0.0, 8.0};  // zoomed twice, as DPE leaves a saved genome's intervals
  ga.start_around(genome, intervals, 0.05);

  EXPECT_EQ(ga.population()[0], genome);
  EXPECT_EQ(ga.encoding().intervals(), intervals);
  std::size_t differing = 0;
  for (std::size_t i = 1; i < ga.population().size(); ++i)
    for (std::size_t b = 0; b < genome.size(); ++b) differing += ga.population()[i][b] != genome[b];
  const double fraction = static_cast<double>(differing) / (199.0 * 200.0);
  EXPECT_NEAR(fraction, 0.05, 0.005);  // 39,800 bits: the standard error is 0.001

  GeneticAlgorithm again(settings, weights(50), 9);
  again.start_around(genome, intervals, 0.05);
  EXPECT_EQ(again.population(), ga.population());
}

TEST(StartAround, OnlyBeforeGenerationZeroIsRecorded) {
  GaSettings settings;
  settings.population_size = 4;
  GeneticAlgorithm ga(settings, weights(2), 1);
  const std::vector<std::size_t> all = ga.needs_evaluation();
  ga.record(all, std::vector<double>(all.size(), 1.0), 0);
  EXPECT_THROW(ga.start_around(random_bits(8, 2), ga.encoding().intervals(), 0.0), Error);
}

// A tiny walker3d experiment that starts around `from`.
Config walker3d_from(const std::filesystem::path& from) {
  Config config = testing::defaults("walker3d");
  for (const char* assignment : {"task.duration=2", "ga.population_size=4", "ga.total_trials=4", "run.threads=1",
                                 "run.rescore_draws=0", "run.final_candidates=1", "run.from_flip_rate=0"})
    config.set_from_string(assignment);
  config.set("run.from", from.string());
  return config;
}

TEST(StartGenome, APlanarWalkerGenomeStartsAWalker3dRunOnItsOwnIntervals) {
  const testing::ScratchFolder scratch;
  const Config planar = testing::defaults("walker");
  GenomeRecord genome = testing::random_genome(planar, 21);
  Encoding zoomed = make_encoding(planar, find_task_kind(testing::test_tasks(), "walker").parameters(planar));
  for (std::size_t p : {0u, 7u}) {  // each zoomed once, as DPE leaves a saved genome's intervals
    Interval& i = zoomed.intervals()[p];
    i = {i.lo, 0.5 * (i.lo + i.hi)};
  }
  genome.intervals = zoomed.intervals();
  genome.parameters = zoomed.decode(genome.bits);
  // The zooms change what the bits decode to, so a run on the full ranges would not match.
  ASSERT_NE(genome.parameters, make_encoding(planar, zoomed.params()).decode(genome.bits));
  const auto from = testing::write_genome_file(scratch / "planar.json", genome);

  start_run(walker3d_from(from), scratch / "run", testing::test_tasks(), {});

  // With no flips every member is the genome, so generation 0's best decodes to its values.
  const Checkpoint checkpoint = read_checkpoint(scratch / "run" / "checkpoint.json");
  ASSERT_FALSE(checkpoint.lineage.empty());
  EXPECT_EQ(checkpoint.lineage.front().parameters, genome.parameters);
  EXPECT_EQ(read_file(scratch / "run" / "from.json"), read_file(from));
  EXPECT_EQ(testing::config_from_json(checkpoint.config, "checkpoint").get_string("run.from"), from.string());
}

std::string start_error(const GenomeRecord& genome, const Config& run) {
  const testing::ScratchFolder scratch;
  const auto path = testing::write_genome_file(scratch / "from.json", genome);
  const Encoding encoding = make_encoding(run, find_task_kind(testing::test_tasks(), run.task_name()).parameters(run));
  try {
    read_start_genome(path, encoding, run, testing::test_tasks());
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find("run.from: " + path.string()), std::string::npos) << message;
    return message;
  }
  ADD_FAILURE() << "the genome was taken";
  return {};
}

TEST(StartGenome, AnotherArchitectureIsOneLineNamingTheCounts) {
  const std::string message =
      start_error(testing::random_genome(testing::defaults("chemotaxis"), 3), testing::defaults("walker3d"));
  EXPECT_NE(message.find("a 'chemotaxis' genome of 24 parameters; task 'walker3d' evolves 50"), std::string::npos)
      << message;
}

TEST(StartGenome, AnotherBitCountOrGridIsOneLineNamingIt) {
  Config five_bits = testing::defaults("walker");
  five_bits.set("encoding.bits_per_parameter", std::int64_t{5});
  EXPECT_NE(start_error(testing::random_genome(five_bits, 3), testing::defaults("walker3d"))
                .find("it has 5 bits per parameter, this run 4"),
            std::string::npos);
  Config inclusive = testing::defaults("walker");
  inclusive.set("encoding.grid", std::string("inclusive"));
  EXPECT_NE(start_error(testing::random_genome(inclusive, 3), testing::defaults("walker3d"))
                .find("it was encoded on the 'inclusive' grid, this run uses 'gaucsd'"),
            std::string::npos);
}

TEST(StartGenome, AnIntervalOutsideTheRunsRangeIsOneLineNamingTheParameter) {
  GenomeRecord genome = testing::random_genome(testing::defaults("walker"), 3);
  Config narrow = testing::defaults("walker3d");
  narrow.set("encoding.weight_range", std::vector<double>{-8.0, 8.0});
  const std::string message = start_error(genome, narrow);
  EXPECT_NE(message.find("interval [-16, 16] lies outside this run's range [-8, 8]"), std::string::npos) << message;
}

}  // namespace
}  // namespace evodyn
