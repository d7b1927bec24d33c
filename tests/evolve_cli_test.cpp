// `evodyn evolve` end to end, through the CLI binary, on De Jong's F1.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kConfig = std::string(EVODYN_SOURCE_DIR) + "/configs/dejong_f1.toml";

using evodyn::testing::CliOutcome;
using evodyn::testing::spawn_cli;

class EvolveCli : public evodyn::testing::CliTest {
 protected:
  std::vector<std::string> evolve(const fs::path& out, const std::string& trials, const std::string& threads) {
    return {"evolve", "--config", kConfig, "--set", "ga.total_trials=" + trials, "--set", "ga.population_size=30",
            "--set", "ga.options=cela", "--set", "run.rescore_draws=5", "--seed", "5", "--threads", threads,
            "--out", out.string(), "--quiet"};
  }
  std::string log_without_seconds(const fs::path& dir) {
    std::istringstream in(evodyn::read_file(dir / "log.csv"));
    std::string out;
    for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  }
  void expect_same_results(const fs::path& a, const fs::path& b) {
    EXPECT_EQ(evodyn::read_file(a / "best.json"), evodyn::read_file(b / "best.json"));
    EXPECT_EQ(evodyn::read_file(a / "structures.json"), evodyn::read_file(b / "structures.json"));
    EXPECT_EQ(log_without_seconds(a), log_without_seconds(b));
  }
};

TEST_F(EvolveCli, WritesTheRunFolderAndASummaryWithSelectedAndRescoredBest) {
  const CliOutcome o = run(evolve(root_ / "run", "600", "1"));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.err, "") << "--quiet";
  EXPECT_NE(o.out.find("(one draw; saved structure #"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("re-scored"), std::string::npos) << o.out;
  for (const char* f : {"config.toml", "log.csv", "dpe.log", "best.json", "structures.json", "checkpoint.json",
                        "result.json", "fitness.png"})
    EXPECT_TRUE(fs::exists(root_ / "run" / f)) << f;
  const std::string log = evodyn::read_file(root_ / "run" / "log.csv");
  EXPECT_EQ(log.substr(0, log.find('\n')),
            "generation,trials,evaluated,best,mean,std,best_ever,bias,converged,dpe_zooms,diverged,seconds");
  // The budget rule (GAucsd's reports, every 64 trials for a budget of 600): the run stops at the
  // first generation boundary at or past the first report at or past the budget, 640.
  const auto result = nlohmann::json::parse(evodyn::read_file(root_ / "run" / "result.json"));
  EXPECT_EQ(result["trials"], 660);
  // best.json is the saved structure with the lowest mean over fresh draws, not the luckiest draw.
  const auto means = result["best"]["candidate_means"].get<std::vector<double>>();
  ASSERT_EQ(means.size(), 10u);
  const auto chosen = result["best"]["chosen_rank"].get<std::size_t>();
  for (double m : means) EXPECT_LE(means[chosen], m);
  const auto structures = nlohmann::json::parse(evodyn::read_file(root_ / "run" / "structures.json"));
  const auto best = nlohmann::json::parse(evodyn::read_file(root_ / "run" / "best.json"));
  EXPECT_EQ(best["bits"], structures[chosen]["bits"]);
  EXPECT_EQ(best["fitness"], result["best"]["selected_fitness"]);
  EXPECT_LE(structures[0]["fitness"].get<double>(), best["fitness"].get<double>());
  // The saved config re-runs the experiment.
  const CliOutcome again = run({"evolve", "--config", (root_ / "run" / "config.toml").string(), "--out",
                             (root_ / "again").string(), "--quiet"});
  ASSERT_EQ(again.status, 0) << again.err;
  expect_same_results(root_ / "run", root_ / "again");
}

TEST_F(EvolveCli, SameSeedGivesIdenticalResultsWithOneAndTwoThreads) {
  ASSERT_EQ(run(evolve(root_ / "one", "900", "1")).status, 0);
  ASSERT_EQ(run(evolve(root_ / "two", "900", "2")).status, 0);
  expect_same_results(root_ / "one", root_ / "two");
}

TEST_F(EvolveCli, KilledRunResumesToTheSameResultsAsAnUninterruptedOne) {
  ASSERT_EQ(run(evolve(root_ / "whole", "3000", "2")).status, 0);
  const pid_t pid = spawn_cli(evolve(root_ / "killed", "3000", "2"), root_ / "k.out", root_ / "k.err");
  // Wait until a few generations are checkpointed, then kill without warning.
  for (int i = 0; i < 2000; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    try {
      const auto c = nlohmann::json::parse(evodyn::read_file(root_ / "killed" / "checkpoint.json"));
      if (c["history"].size() >= 10) break;
    } catch (const std::exception&) {
    }
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  const CliOutcome resumed = run({"evolve", "--resume", (root_ / "killed").string(), "--threads", "1", "--quiet"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expect_same_results(root_ / "whole", root_ / "killed");

  const CliOutcome finished = run({"evolve", "--resume", (root_ / "killed").string()});
  EXPECT_EQ(finished.status, 0);
  EXPECT_NE(finished.out.find("already finished"), std::string::npos) << finished.out;
}

TEST_F(EvolveCli, CorruptCheckpointFailsWithOneLineNamingTheFile) {
  ASSERT_EQ(run({"evolve", "--config", kConfig, "--out", (root_ / "run").string(), "--pause-after", "2", "--quiet"}).status, 0);
  const fs::path checkpoint = root_ / "run" / "checkpoint.json";
  const std::string text = evodyn::read_file(checkpoint);
  evodyn::write_file_atomically(checkpoint, text.substr(0, text.size() / 3));
  const CliOutcome o = run({"evolve", "--resume", (root_ / "run").string()});
  EXPECT_NE(o.status, 0);
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_NE(o.err.find(checkpoint.string()), std::string::npos) << o.err;

  const CliOutcome missing = run({"evolve", "--resume", (root_ / "nowhere").string()});
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.err.find("checkpoint.json"), std::string::npos) << missing.err;
}

TEST_F(EvolveCli, RejectsAModelForABodilessTaskAndConfigOptionsOnResume) {
  const CliOutcome model = run({"evolve", "--config", kConfig, "--model", "leg.xml", "--out", (root_ / "m").string()});
  EXPECT_NE(model.status, 0);
  EXPECT_NE(model.err.find("--model"), std::string::npos) << model.err;
  EXPECT_FALSE(fs::exists(root_ / "m"));
  const CliOutcome mixed = run({"evolve", "--resume", (root_ / "m").string(), "--seed", "3"});
  EXPECT_NE(mixed.status, 0);
  EXPECT_NE(mixed.err.find("--resume"), std::string::npos) << mixed.err;
}

TEST_F(EvolveCli, InfoJsonDescribesTheExperiment) {
  const CliOutcome o = run({"info", "--config", kConfig, "--json"});
  ASSERT_EQ(o.status, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["task"], "dejong_f1");
  EXPECT_EQ(j["parameters"], 3);
  EXPECT_EQ(j["bits"], 30);
  EXPECT_EQ(j["ga"]["population_size"], 50);
}

}  // namespace
