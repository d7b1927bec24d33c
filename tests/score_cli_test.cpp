// `evodyn score` re-scores a saved genome as the paper measures it (evolution-only settings
// off), the same whatever the thread count. Its bad requests are in robustness_cli_test.
#include <gtest/gtest.h>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/io/genome_file.hpp"
#include "evodyn/eval/rescore.hpp"
#include "evodyn/eval/task.hpp"
#include "support/experiments.hpp"
#include "support/genome_files.hpp"
#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using evodyn::Config;

class ScoreCli : public evodyn::testing::CliTest {
 protected:
  // A random chemotaxis genome on short trials, so that a score takes milliseconds.
  fs::path write_genome() {
    evodyn::Config config = evodyn::testing::defaults("chemotaxis");
    config.set("task.duration", 4.0);
    config.set("task.duration_jitter", 0.5);
    evodyn::GenomeRecord genome = evodyn::testing::random_genome(config, 12);
    genome.error = 123.0;
    const fs::path path = evodyn::testing::write_genome_file(root_ / "best.json", genome);
    return path;
  }

  nlohmann::json score(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"score", "--genome", (root_ / "best.json").string(), "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto outcome = run(args);
    EXPECT_EQ(outcome.status, 0) << outcome.err;
    return nlohmann::json::parse(outcome.out);
  }
};

TEST(ScoringConfig, TurnsOffTrialLengthJitterAndKeepsEverythingElse) {
  Config config = evodyn::testing::defaults("chemotaxis");
  config.set("task.duration_jitter", 0.3);
  config.set("task.duration", 80.0);
  const Config scoring = config.for_scoring();
  EXPECT_EQ(scoring.get_double("task.duration_jitter"), 0.0);
  EXPECT_EQ(scoring.get_double("task.duration"), 80.0);
  EXPECT_EQ(scoring.to_json().size(), config.to_json().size());
  EXPECT_EQ(config.get_double("task.duration_jitter"), 0.3);  // the original is untouched
}

TEST_F(ScoreCli, ScoresAtTheFixedDurationUnlessAskedForTheEvolvedSettings) {
  const fs::path path = write_genome();
  const auto exact = score({"--draws", "40", "--seed", "5", "--threads", "1"});
  const auto evolved = score({"--draws", "40", "--seed", "5", "--threads", "1", "--as-evolved"});

  // The same numbers as re-scoring in-process on the config as the paper measures it.
  const evodyn::GenomeRecord genome = evodyn::testing::read_genome(path);
  for (const bool as_evolved : {false, true}) {
    const Config config = as_evolved ? genome.config : genome.config.for_scoring();
    const auto evaluator = evodyn::make_evaluator(evodyn::testing::make_task(config)->shared_model(), 1);
    const evodyn::Rescore r = evodyn::rescore(*evaluator, genome.parameters, 5, 40);
    const auto& cli = as_evolved ? evolved : exact;
    EXPECT_EQ(cli["mean"].get<double>(), r.mean) << as_evolved;
    EXPECT_EQ(cli["std"].get<double>(), r.std) << as_evolved;
  }
  EXPECT_NE(exact["mean"].get<double>(), evolved["mean"].get<double>());  // jitter changes the trials
  EXPECT_EQ(exact["draws"], 40);
  EXPECT_EQ(exact["single_draw"].get<double>(), 123.0);
  EXPECT_EQ(exact["model"], "chemotaxis.xml");
}

TEST_F(ScoreCli, TheThreadCountDoesNotChangeTheScore) {
  write_genome();
  const auto one = score({"--draws", "30", "--threads", "1"});
  const auto two = score({"--draws", "30", "--threads", "2"});
  EXPECT_EQ(one["mean"].get<double>(), two["mean"].get<double>());
  EXPECT_EQ(one["std"].get<double>(), two["std"].get<double>());
}

}  // namespace
