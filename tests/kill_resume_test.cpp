// `evodyn evolve` killed with SIGKILL at several moments and resumed each time ends
// with the results of an uninterrupted run, and no kill leaves a corrupt file behind.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/base/rng.hpp"
#include "support/cli_runner.hpp"
#include "support/run_folders.hpp"

namespace {

namespace fs = std::filesystem;
using evodyn::testing::CliOutcome;
using evodyn::testing::lines_of;
using Clock = std::chrono::steady_clock;

const std::string kConfig = std::string(EVODYN_SOURCE_DIR) + "/configs/dejong_f1.toml";
constexpr int kKills = 5;

// What a reader may find in a run folder at any moment: every finished file whole.
void expect_consistent_folder(const fs::path& dir, int kill) {
  if (!fs::exists(dir)) return;  // killed before the run folder was made
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path& p = entry.path();
    if (p.extension() != ".json") continue;
    EXPECT_NO_THROW((void)nlohmann::json::parse(evodyn::read_file(p))) << "kill " << kill << ": " << p;
  }
  if (!fs::exists(dir / "log.csv")) return;
  const auto rows = lines_of(evodyn::read_file(dir / "log.csv"));
  ASSERT_FALSE(rows.empty()) << "kill " << kill;
  const auto columns = std::count(rows[0].begin(), rows[0].end(), ',');
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(std::count(rows[r].begin(), rows[r].end(), ','), columns) << "kill " << kill << " row " << r;
    EXPECT_EQ(rows[r].substr(0, rows[r].find(',')), std::to_string(r - 1)) << "kill " << kill << ": generations in order";
  }
  // The log is written before the checkpoint of the same generation, never after.
  if (fs::exists(dir / "checkpoint.json")) {
    const auto checkpoint = nlohmann::json::parse(evodyn::read_file(dir / "checkpoint.json"));
    EXPECT_GE(rows.size() - 1, checkpoint["history"].size()) << "kill " << kill;
  }
}

void wait_for_file(const fs::path& path, std::chrono::seconds limit) {
  const auto give_up = Clock::now() + limit;
  while (!fs::exists(path) && Clock::now() < give_up) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

class KillResume : public evodyn::testing::CliTest {
 protected:
  std::vector<std::string> start_args(const fs::path& out, const std::string& threads) {
    // Mutation keeps the population from converging, so the run spends its whole budget (~350 generations).
    return {"evolve", "--config", kConfig, "--set", "ga.total_trials=7500", "--set", "ga.population_size=30",
            "--set", "ga.mutation_rate=0.02", "--set", "ga.maximum_bias=1", "--set", "run.rescore_draws=5",
            "--seed", "11", "--threads", threads, "--out", out.string(), "--quiet"};
  }
};

TEST_F(KillResume, FiveKillsAtRandomMomentsChangeNothing) {
  const auto whole_start = Clock::now();
  ASSERT_EQ(run(start_args(root_ / "whole", "1")).status, 0);
  const double whole_seconds = std::chrono::duration<double>(Clock::now() - whole_start).count();

  // Each session is killed after a fixed-seed random share of one whole run's time, so the
  // kills fall at different generations and at different points within a generation.
  evodyn::Rng moments(20261212);
  const fs::path dir = root_ / "killed";
  int interrupted = 0;
  for (int kill = 0; kill < kKills; ++kill) {
    // Before the first checkpoint exists there is nothing to resume: the run starts over.
    const bool resuming = fs::exists(dir / "checkpoint.json");
    const std::vector<std::string> args =
        resuming ? std::vector<std::string>{"evolve", "--resume", dir.string(), "--threads", "2", "--quiet"}
                 : start_args(dir, "2");
    const pid_t pid = evodyn::testing::spawn_cli(args, root_ / "k.out", root_ / "k.err");
    // A loaded machine can take longer to start the process than a kill's delay: the first
    // session waits for its first checkpoint, so every kill leaves something to resume.
    if (!resuming) wait_for_file(dir / "checkpoint.json", std::chrono::seconds(60));
    const double delay = whole_seconds * moments.uniform(0.02, 0.3);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) ++interrupted;
    else EXPECT_EQ(WEXITSTATUS(status), 0) << evodyn::read_file(root_ / "k.err");
    expect_consistent_folder(dir, kill);
  }
  EXPECT_GE(interrupted, 2) << "most kills should land while the run is going";

  const CliOutcome resumed = run({"evolve", "--resume", dir.string(), "--quiet"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  evodyn::testing::expect_same_results(root_ / "whole", dir);
  expect_consistent_folder(dir, kKills);
}

}  // namespace
