#include "evodyn/base/read_file.hpp"
#include "evodyn/run/evolution_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/io/genome_file.hpp"
#include "support/experiments.hpp"
#include "support/noisy_sphere_task.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

Config small_experiment() {
  Config c = evodyn::testing::defaults("noisy_sphere");
  c.set_from_string("task.dimensions=5");
  c.set_from_string("task.noise=0.5");
  c.set_from_string("task.diverge_above=14");  // the top level of parameter 0 blows up
  c.set_from_string("ga.population_size=30");
  c.set_from_string("ga.total_trials=750");
  c.set_from_string("ga.report_interval=30");  // a report every generation: the budget is met exactly
  c.set_from_string("ga.mutation_rate=0.01");
  c.set_from_string("ga.dpe_time_constant=2");
  c.set_from_string("ga.maximum_bias=1");
  c.set_from_string("ga.max_gens_without_eval=0");
  c.set_from_string("run.seed=11");
  c.set_from_string("run.rescore_draws=40");
  return c;
}

// The log without its wall-time column, the one column allowed to differ.
std::string log_without_seconds(const fs::path& dir) {
  std::istringstream in(read_file(dir / "log.csv"));
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

class EvolutionRunTest : public ::testing::Test {
 protected:

  void expect_same_results(const fs::path& a, const fs::path& b) {
    EXPECT_EQ(read_file(a / "best.json"), read_file(b / "best.json"));
    EXPECT_EQ(read_file(a / "structures.json"), read_file(b / "structures.json"));
    EXPECT_EQ(read_file(a / "dpe.log"), read_file(b / "dpe.log"));
    EXPECT_EQ(read_file(a / "lineage.csv"), read_file(b / "lineage.csv"));
    EXPECT_EQ(read_file(a / "config.toml"), read_file(b / "config.toml"));
    EXPECT_EQ(log_without_seconds(a), log_without_seconds(b));
  }

  testing::ScratchFolder scratch_;
  const fs::path& root_ = scratch_.path();
  RunOptions serial_{1};
  RunOptions threaded_{2};
};

std::vector<std::vector<std::string>> csv_rows(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(path));
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) rows.back().push_back(cell);
  }
  return rows;
}

TEST_F(EvolutionRunTest, TheLineageHoldsEachGenerationsBestDecodedAsItWasEvaluated) {
  start_run(small_experiment(), root_ / "run", testing::test_tasks(), serial_);
  const auto lineage = csv_rows(root_ / "run" / "lineage.csv");
  const auto log = csv_rows(root_ / "run" / "log.csv");
  ASSERT_EQ(lineage.size(), 26u) << "a header and 25 generations";
  EXPECT_EQ(lineage[0][0], "generation");
  EXPECT_EQ(lineage[0][1], "error");
  const std::size_t params = lineage[0].size() - 2;
  ASSERT_GT(params, 0u);
  for (std::size_t g = 1; g < lineage.size(); ++g) {
    ASSERT_EQ(lineage[g].size(), params + 2);
    EXPECT_EQ(lineage[g][0], std::to_string(g - 1));
    EXPECT_EQ(lineage[g][1], log[g][3]) << "the generation's best, as log.csv's best column";
    // The noisy sphere adds [0, 0.5) to the noiseless error of the parameters it was given.
    double noiseless = 0;
    for (std::size_t p = 0; p < params; ++p) noiseless += std::pow(std::stod(lineage[g][2 + p]) - 3, 2);
    EXPECT_GE(std::stod(lineage[g][1]), noiseless - 1e-9) << "generation " << g - 1;
    EXPECT_LT(std::stod(lineage[g][1]), noiseless + 0.5) << "generation " << g - 1;
  }
}

TEST_F(EvolutionRunTest, WritesEveryFileWithTheDocumentedContents) {
  const RunSummary s = start_run(small_experiment(), root_ / "run", testing::test_tasks(), serial_);
  EXPECT_TRUE(s.finished);
  EXPECT_EQ(s.trials, 750);
  EXPECT_EQ(s.generations, 25);
  for (const char* file : {"config.toml", "log.csv", "dpe.log", "lineage.csv", "best.json", "structures.json",
                           "checkpoint.json", "result.json"})
    EXPECT_TRUE(fs::exists(root_ / "run" / file)) << file;

  std::istringstream log(read_file(root_ / "run" / "log.csv"));
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header, "generation,trials,evaluated,best,mean,std,best_ever,bias,converged,dpe_zooms,diverged,seconds");
  std::vector<std::string> rows;
  for (std::string line; std::getline(log, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 25u);
  EXPECT_EQ(rows.back().substr(0, rows.back().find(',', 3)), "24,750");

  const GenomeRecord best = evodyn::testing::read_genome(root_ / "run" / "best.json");
  EXPECT_EQ(best.error, s.selected_error);
  ASSERT_TRUE(best.rescored_mean.has_value());
  EXPECT_EQ(best.rescore_draws, 40);
  EXPECT_EQ(*best.rescored_mean, *s.rescored_mean);
  // Noise is in [0, 0.5): the mean over fresh draws sits within it of the noiseless error.
  double noiseless = 0;
  for (double p : best.parameters) noiseless += (p - 3) * (p - 3);
  EXPECT_GE(*best.rescored_mean, noiseless);
  EXPECT_LT(*best.rescored_mean, noiseless + 0.5);
  EXPECT_EQ(best.config.get_int("run.threads"), 0);

  const auto result = nlohmann::json::parse(read_file(root_ / "run" / "result.json"));
  EXPECT_EQ(result["trials"], 750);
  EXPECT_EQ(result["best"]["rescored"]["draws"], 40);
  const auto structures = nlohmann::json::parse(read_file(root_ / "run" / "structures.json"));
  ASSERT_FALSE(structures.empty());
  EXPECT_EQ(genome_from_json(structures[0], "structures[0]", testing::test_tasks()).error, best.error);
}

TEST_F(EvolutionRunTest, DpeLogHasOneLinePerZoom) {
  start_run(small_experiment(), root_ / "run", testing::test_tasks(), serial_);
  const std::string dpe = read_file(root_ / "run" / "dpe.log");
  const auto lines = std::count(dpe.begin(), dpe.end(), '\n');
  const auto checkpoint = nlohmann::json::parse(read_file(root_ / "run" / "checkpoint.json"));
  EXPECT_EQ(lines, static_cast<long>(checkpoint["zooms"].size()));
  EXPECT_EQ(lines, checkpoint["history"].back()[9].get<long>()) << "log.csv's dpe_zooms column";
  EXPECT_GT(lines, 0) << "this experiment is meant to zoom:\n" << dpe;
}

TEST_F(EvolutionRunTest, ResultsDoNotDependOnTheThreadCount) {
  start_run(small_experiment(), root_ / "one", testing::test_tasks(), serial_);
  start_run(small_experiment(), root_ / "two", testing::test_tasks(), threaded_);
  expect_same_results(root_ / "one", root_ / "two");
  const auto log = read_file(root_ / "one" / "log.csv");
  EXPECT_NE(log.find(",1,"), std::string::npos) << "some genomes should have diverged";
}

TEST_F(EvolutionRunTest, PausedAndResumedRunEndsBitIdenticalToAnUninterruptedOne) {
  start_run(small_experiment(), root_ / "whole", testing::test_tasks(), serial_);
  RunOptions pause = threaded_;
  pause.pause_after_generations = 7;
  const RunSummary first = start_run(small_experiment(), root_ / "parts", testing::test_tasks(), pause);
  EXPECT_FALSE(first.finished);
  EXPECT_EQ(first.generations, 7);
  pause.threads = 1;
  pause.pause_after_generations = 9;
  EXPECT_EQ(resume_run(root_ / "parts", testing::test_tasks(), pause).generations, 16);
  // A crash between generations: the last copy of the folder is all there is.
  fs::copy(root_ / "parts", root_ / "copy");
  const RunSummary last = resume_run(root_ / "copy", testing::test_tasks(), threaded_);
  EXPECT_TRUE(last.finished);
  expect_same_results(root_ / "whole", root_ / "copy");

  const RunSummary again = resume_run(root_ / "copy", testing::test_tasks(), serial_);
  EXPECT_TRUE(again.was_already_finished);
  EXPECT_EQ(again.trials, last.trials);
  EXPECT_EQ(again.rescored_mean, last.rescored_mean);
}

TEST_F(EvolutionRunTest, ACorruptOrMissingCheckpointIsAnErrorNamingTheFile) {
  RunOptions pause = serial_;
  pause.pause_after_generations = 2;
  start_run(small_experiment(), root_ / "run", testing::test_tasks(), pause);
  const fs::path checkpoint = root_ / "run" / "checkpoint.json";
  const std::string text = read_file(checkpoint);
  for (const std::string& bad : {text.substr(0, text.size() / 2), std::string("{\"format\": \"evodyn-checkpoint\"}")}) {
    write_file_atomically(checkpoint, bad);
    try {
      resume_run(root_ / "run", testing::test_tasks(), serial_);
      ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(checkpoint.string()), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  fs::remove(checkpoint);
  EXPECT_THROW(resume_run(root_ / "run", testing::test_tasks(), serial_), Error);
}

TEST_F(EvolutionRunTest, StartingIntoAFolderThatHoldsARunIsRefused) {
  RunOptions pause = serial_;
  pause.pause_after_generations = 1;
  start_run(small_experiment(), root_ / "run", testing::test_tasks(), pause);
  EXPECT_THROW(start_run(small_experiment(), root_ / "run", testing::test_tasks(), serial_), Error);
}

}  // namespace
}  // namespace evodyn
