// Two evodyn processes on one run folder: while a run goes on, `evolve --resume` of its folder is
// refused in one line naming the running process, and leaves the run's files alone; once the
// run has stopped, the same resume continues it.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "evodyn/base/read_file.hpp"
#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

class RunLockCli : public evodyn::testing::CliTest {};

TEST_F(RunLockCli, AResumeWhileTheRunGoesOnIsRefusedAndWorksOnceItStops) {
  const fs::path dir = root_ / "run";
  // Far more generations than the test waits for: the run is still going when the resume comes.
  const pid_t running = evodyn::testing::spawn_cli(
      {"evolve", "--config", std::string(EVODYN_SOURCE_DIR) + "/configs/chemotaxis.toml", "--set",
       "ga.population_size=10", "--set", "ga.total_trials=100000", "--set", "ga.maximum_bias=1", "--set",
       "run.rescore_draws=2", "--set", "run.final_candidates=2", "--set", "run.selection_draws=2", "--threads", "1",
       "--out", dir.string(), "--quiet"},
      root_ / "running.out", root_ / "running.err");
  const auto give_up = Clock::now() + std::chrono::minutes(2);
  while (!fs::exists(dir / "checkpoint.json") && Clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(dir / "checkpoint.json"));

  const evodyn::testing::CliOutcome refused = run({"evolve", "--resume", dir.string(), "--quiet"});
  EXPECT_EQ(refused.status, 1);
  EXPECT_TRUE(evodyn::testing::one_line(refused.err)) << refused.err;
  EXPECT_NE(refused.err.find("another evodyn is running this run (process " + std::to_string(running) + ")"),
            std::string::npos)
      << refused.err;

  ::kill(running, SIGTERM);
  int status = 0;
  waitpid(running, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 143) << evodyn::read_file(root_ / "running.err");
  const evodyn::testing::CliOutcome resumed =
      run({"evolve", "--resume", dir.string(), "--pause-after", "1", "--quiet"});
  EXPECT_EQ(resumed.status, 0) << resumed.err;
}

}  // namespace
