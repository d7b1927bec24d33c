// SIGINT and SIGTERM sent to a running `evodyn evolve`: the run stops at a genome or
// generation boundary, says in one line where it stopped and how to continue, exits as
// shells expect (130, 143), and a resume ends with the files of an uninterrupted run. A
// second signal stops it at once, still leaving no temporary or torn file. A render stopped
// the same way leaves whole frames only: no video, no filmstrip, no temporary.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "evodyn/base/read_file.hpp"
#include "support/cli_runner.hpp"
#include "support/experiments.hpp"
#include "support/genome_files.hpp"
#include "support/run_folders.hpp"

namespace {

namespace fs = std::filesystem;
using evodyn::testing::CliOutcome;
using Clock = std::chrono::steady_clock;

const std::string kConfig = std::string(EVODYN_SOURCE_DIR) + "/configs/chemotaxis.toml";

std::size_t generations_logged(const fs::path& dir) {
  if (!fs::exists(dir / "log.csv")) return 0;
  const auto lines = evodyn::testing::lines_of(evodyn::read_file(dir / "log.csv"));
  return lines.empty() ? 0 : lines.size() - 1;
}

std::size_t generations_checkpointed(const fs::path& dir) {
  return nlohmann::json::parse(evodyn::read_file(dir / "checkpoint.json"))["history"].size();
}

class StopSignals : public evodyn::testing::CliTest {
 protected:
  // A small chemotaxis run on two threads: a generation takes long enough that a signal
  // lands inside one, and the run has far more generations than the test waits for.
  std::vector<std::string> start_args(const fs::path& out) {
    return {"evolve", "--config", kConfig, "--set", "ga.population_size=10", "--set", "ga.total_trials=200",
            "--set", "ga.maximum_bias=1", "--set", "run.rescore_draws=2", "--set", "run.final_candidates=2",
            "--set", "run.selection_draws=2", "--seed", "5", "--threads", "2", "--out", out.string(), "--quiet"};
  }

  // Starts the run into `dir`, waits until its log holds three generations, sends `signals` one
  // after another and waits for the process; its raw wait status.
  int interrupt(const fs::path& dir, const std::vector<int>& signals) {
    return interrupt(start_args(dir), [&] { return generations_logged(dir) >= 3; }, signals);
  }

  template <class Ready>
  int interrupt(const std::vector<std::string>& args, Ready ready, const std::vector<int>& signals) {
    const pid_t pid = evodyn::testing::spawn_cli(args, root_ / "stdout", root_ / "stderr");
    const auto give_up = Clock::now() + std::chrono::minutes(5);
    while (!ready() && Clock::now() < give_up) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    for (int signal : signals) ::kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
  }

  void expect_whole_files(const fs::path& dir) {
    EXPECT_TRUE(evodyn::testing::temporary_files(dir).empty());
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".json")
        EXPECT_TRUE(nlohmann::json::accept(evodyn::read_file(entry.path()))) << entry.path();
  }

  void expect_resume_matches_whole(const fs::path& dir) {
    ASSERT_EQ(run(start_args(root_ / "whole")).status, 0);
    const CliOutcome resumed = run({"evolve", "--resume", dir.string(), "--quiet"});
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    evodyn::testing::expect_same_results(root_ / "whole", dir);
  }
};

class OneStopSignal : public StopSignals, public ::testing::WithParamInterface<int> {};

TEST_P(OneStopSignal, StopsWithOneLineAndTheShellsExitStatusAndResumesIdentically) {
  const int signal = GetParam();
  const fs::path dir = root_ / "stopped";
  const int status = interrupt(dir, {signal});
  ASSERT_TRUE(WIFEXITED(status)) << "the signal is handled, not fatal";
  EXPECT_EQ(WEXITSTATUS(status), 128 + signal);

  const std::string err = evodyn::read_file(root_ / "stderr");
  const std::size_t reached = generations_checkpointed(dir);
  ASSERT_GE(reached, 1u);
  const std::string name = signal == SIGINT ? "SIGINT" : "SIGTERM";
  EXPECT_EQ(err.rfind("evodyn: stopped by " + name + " after generation " + std::to_string(reached - 1) + " (", 0), 0u)
      << err;
  EXPECT_NE(err.find("; continue with: evodyn evolve --resume " + dir.string() + "\n"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(dir / "result.json"));
  expect_whole_files(dir);
  expect_resume_matches_whole(dir);
}

INSTANTIATE_TEST_SUITE_P(SigintAndSigterm, OneStopSignal, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) { return info.param == SIGINT ? "SIGINT" : "SIGTERM"; });

TEST_F(StopSignals, AStopInsideGenerationZeroSaysSoAndResumesIdentically) {
  // Generation 0 of 500 genomes takes about a second: the signal lands inside it. The last
  // --set of a key wins, so these come after start_args' own population and budget.
  auto args = [&](const fs::path& out) {
    std::vector<std::string> a = start_args(out);
    a.insert(a.end(), {"--set", "ga.population_size=500", "--set", "ga.total_trials=1000", "--set",
                       "task.duration=50"});
    return a;
  };
  const fs::path dir = root_ / "stopped";
  const int status = interrupt(args(dir), [&] { return fs::exists(dir / "checkpoint.json"); }, {SIGTERM});
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const std::string err = evodyn::read_file(root_ / "stderr");
  EXPECT_NE(err.find("evodyn: stopped by SIGTERM before generation 0 finished; continue with:"), std::string::npos)
      << err;
  EXPECT_EQ(generations_checkpointed(dir), 0u);
  expect_whole_files(dir);

  ASSERT_EQ(run(args(root_ / "whole")).status, 0);
  const CliOutcome resumed = run({"evolve", "--resume", dir.string(), "--quiet"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  evodyn::testing::expect_same_results(root_ / "whole", dir);
}

TEST_F(StopSignals, ASecondSigintStopsAtOnceWithoutATornFile) {
  const fs::path dir = root_ / "stopped";
  const int status = interrupt(dir, {SIGINT, SIGINT});
  // The second signal ends the process by SIGINT's default action, unless the first one had
  // already brought it to its exit.
  const bool ended_by_signal = WIFSIGNALED(status) && WTERMSIG(status) == SIGINT;
  const bool exited_stopped = WIFEXITED(status) && WEXITSTATUS(status) == 130;
  EXPECT_TRUE(ended_by_signal || exited_stopped) << status;
  expect_whole_files(dir);
  expect_resume_matches_whole(dir);
}

TEST_F(StopSignals, ARenderStoppedBySigintLeavesWholeFramesOnly) {
  evodyn::Config config = evodyn::testing::defaults("chemotaxis");
  config.set("task.architecture", std::string("single5"));
  const fs::path genome =
      evodyn::testing::write_genome_file(root_ / "genome.json", evodyn::testing::random_genome(config, 3));
  const fs::path out = root_ / "film";
  // Slow motion: far more frames than the test waits for.
  const int status = interrupt({"render", "--genome", genome.string(), "--out", out.string(), "--width", "96",
                                "--height", "72", "--fps", "30", "--speed", "0.5", "--frames-every", "1"},
                               [&] { return fs::exists(out / "frames" / "frame_00002.png"); }, {SIGINT});
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(evodyn::read_file(root_ / "stderr"),
            "evodyn: render stopped by SIGINT before it finished; no file was left half-written\n");
  EXPECT_TRUE(evodyn::testing::temporary_files(out).empty());
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  EXPECT_FALSE(fs::exists(out / "filmstrip.png"));
}

}  // namespace
