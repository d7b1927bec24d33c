// Evaluation across Open MPI ranks: `mpirun -n K evodyn evolve` gives the files of a one-thread
// run for chemotaxis and the walker whatever K and --threads; a worker rank killed mid-run stops
// the run with one line naming the rank and the generation, and the run resumes in one process
// to the uninterrupted result; a rank whose body file differs from rank 0's is refused.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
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

const std::string kChemotaxis = std::string(EVODYN_SOURCE_DIR) + "/configs/chemotaxis.toml";
const std::string kWalker = std::string(EVODYN_SOURCE_DIR) + "/configs/walker_quick.toml";

class MpiRuns : public evodyn::testing::CliTest {
 protected:
  void SetUp() override {
#ifndef EVODYN_MPIRUN
    GTEST_SKIP() << "this build has no MPI";
#else
    // As CI runs: root, one host, more ranks than cores.
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
#endif
  }

  static std::vector<std::string> mpirun_args(int ranks, std::vector<std::string> evodyn_args) {
    std::vector<std::string> args = {"-n", std::to_string(ranks), "--oversubscribe", "--mca", "btl", "self,vader",
                                     EVODYN_BINARY};
    args.insert(args.end(), evodyn_args.begin(), evodyn_args.end());
    return args;
  }

  pid_t spawn_mpirun(int ranks, const std::vector<std::string>& evodyn_args) {
#ifdef EVODYN_MPIRUN
    return evodyn::testing::spawn_program(EVODYN_MPIRUN, mpirun_args(ranks, evodyn_args), root_ / "stdout",
                                          root_ / "stderr");
#else
    return -1;
#endif
  }

  CliOutcome mpirun(int ranks, const std::vector<std::string>& evodyn_args) {
    return evodyn::testing::wait_for_cli(spawn_mpirun(ranks, evodyn_args), root_);
  }

  static std::vector<std::string> chemotaxis_args(const fs::path& out, int generations) {
    return {"evolve", "--config", kChemotaxis, "--set", "ga.population_size=12", "--set",
            "ga.total_trials=" + std::to_string(12 * generations), "--set", "ga.maximum_bias=1", "--set",
            "run.rescore_draws=4", "--set", "run.final_candidates=3", "--set", "run.selection_draws=2", "--seed", "9",
            "--out", out.string(), "--quiet"};
  }

  static std::vector<std::string> with_threads(std::vector<std::string> args, int threads) {
    args.insert(args.end(), {"--threads", std::to_string(threads)});
    return args;
  }

  // Waits until the run's log holds `generations` generations.
  static void wait_for_generations(const fs::path& dir, std::size_t generations) {
    const auto give_up = Clock::now() + std::chrono::minutes(3);
    auto logged = [&] {
      return fs::exists(dir / "log.csv") ? evodyn::testing::lines_of(evodyn::read_file(dir / "log.csv")).size() : 0;
    };
    while (logged() < generations + 1 && Clock::now() < give_up) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }

  void expect_resume_in_one_process_matches_whole(const fs::path& dir) {
    const CliOutcome resumed = run({"evolve", "--resume", dir.string(), "--threads", "2", "--quiet"});
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    ASSERT_EQ(run(with_threads(chemotaxis_args(root_ / "whole", 40), 1)).status, 0);
    evodyn::testing::expect_same_results(root_ / "whole", dir);
  }

  CliOutcome run_on_two_hosts(const std::vector<std::string>& evodyn_args);

  // The final choice and its re-score, which result.json reports beside the timings.
  static nlohmann::json final_choice(const fs::path& dir) {
    return nlohmann::json::parse(evodyn::read_file(dir / "result.json"))["best"];
  }
};

TEST_F(MpiRuns, ChemotaxisOnTwoAndThreeRanksIsTheOneThreadRun) {
  ASSERT_EQ(run(with_threads(chemotaxis_args(root_ / "one", 6), 1)).status, 0);
  for (const auto& [ranks, threads] : {std::pair{2, 1}, {3, 2}}) {
    const fs::path dir = root_ / ("ranks" + std::to_string(ranks));
    const CliOutcome o = mpirun(ranks, with_threads(chemotaxis_args(dir, 6), threads));
    ASSERT_EQ(o.status, 0) << o.err;
    evodyn::testing::expect_same_results(root_ / "one", dir);
    EXPECT_EQ(final_choice(root_ / "one"), final_choice(dir));
  }
}

TEST_F(MpiRuns, WalkerOnTwoRanksIsTheOneThreadRun) {
  const auto args = [](const fs::path& out) {
    return std::vector<std::string>{"evolve", "--config", kWalker, "--set", "ga.population_size=10", "--set",
                                    "ga.total_trials=40", "--set", "task.duration=20", "--set", "ga.maximum_bias=1",
                                    "--set", "run.rescore_draws=3", "--seed", "4", "--out", out.string(), "--quiet"};
  };
  ASSERT_EQ(run(with_threads(args(root_ / "one"), 1)).status, 0);
  const CliOutcome o = mpirun(2, with_threads(args(root_ / "two"), 2));
  ASSERT_EQ(o.status, 0) << o.err;
  evodyn::testing::expect_same_results(root_ / "one", root_ / "two");
  EXPECT_EQ(final_choice(root_ / "one"), final_choice(root_ / "two"));
}

TEST_F(MpiRuns, ScoreOnThreeRanksIsTheOneProcessScore) {
  ASSERT_EQ(run(with_threads(chemotaxis_args(root_ / "run", 2), 1)).status, 0);
  const std::vector<std::string> score = {"score", "--genome", (root_ / "run" / "best.json").string(), "--draws", "9",
                                          "--threads", "1", "--json"};
  const CliOutcome one = run(score);
  ASSERT_EQ(one.status, 0) << one.err;
  const CliOutcome three = mpirun(3, score);
  ASSERT_EQ(three.status, 0) << three.err;
  EXPECT_EQ(nlohmann::json::parse(one.out)["mean"], nlohmann::json::parse(three.out)["mean"]);
  EXPECT_EQ(nlohmann::json::parse(one.out)["std"], nlohmann::json::parse(three.out)["std"]);
}

TEST_F(MpiRuns, GaitWalksOnThreeRanksAreTheOneProcessTally) {
  evodyn::Config config = evodyn::testing::defaults("walker");
  config.set("task.duration", 40.0);
  const auto genome =
      evodyn::testing::write_genome_file(root_ / "walker.json", evodyn::testing::random_genome(config, 12));
  const std::vector<std::string> gait = {"analyze", "gait", "--genome", genome.string(), "--walks", "7", "--json"};
  const CliOutcome one = run(gait);
  ASSERT_EQ(one.status, 0) << one.err;
  const CliOutcome three = mpirun(3, gait);
  ASSERT_EQ(three.status, 0) << three.err;
  EXPECT_EQ(nlohmann::json::parse(one.out)["walks"]["count"], 7);
  EXPECT_EQ(one.out, three.out);
}

// The pid of the rank mpirun started as `rank`, read off each child's environment.
pid_t rank_pid(pid_t mpirun, int rank) {
  const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string pid, command, state;
    pid_t parent = 0;
    if (!(stat >> pid >> command >> state >> parent) || parent != mpirun) continue;
    std::ifstream environ_file(entry.path() / "environ");
    for (std::string variable; std::getline(environ_file, variable, '\0');)
      if (variable == wanted) return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

TEST_F(MpiRuns, AKilledWorkerStopsTheRunNamingItAndTheRunResumesInOneProcess) {
  const fs::path dir = root_ / "killed";
  const pid_t job = spawn_mpirun(3, with_threads(chemotaxis_args(dir, 40), 1));
  wait_for_generations(dir, 3);
  const pid_t worker = rank_pid(job, 1);
  ASSERT_GT(worker, 0);
  ::kill(worker, SIGKILL);
  const CliOutcome o = evodyn::testing::wait_for_cli(job, root_);
  EXPECT_NE(o.status, 0);
  const std::string line = "evodyn: error: rank 1 (pid " + std::to_string(worker) + " on host ";
  const auto at = o.err.find(line);
  ASSERT_NE(at, std::string::npos) << o.err;
  const std::string ours = o.err.substr(at, o.err.find('\n', at) - at);
  EXPECT_NE(ours.find(") stopped answering in generation "), std::string::npos) << ours;
  EXPECT_NE(ours.find("continue with: evodyn evolve --resume " + dir.string()), std::string::npos) << ours;
  EXPECT_TRUE(evodyn::testing::temporary_files(dir).empty());

  expect_resume_in_one_process_matches_whole(dir);
}

TEST_F(MpiRuns, CtrlCOnMpirunStopsEveryRankAtACheckpointThatResumes) {
  const fs::path dir = root_ / "interrupted";
  const pid_t job = spawn_mpirun(2, with_threads(chemotaxis_args(dir, 40), 1));
  wait_for_generations(dir, 3);
  ::kill(job, SIGINT);  // mpirun passes it on to every rank as SIGTERM
  const CliOutcome o = evodyn::testing::wait_for_cli(job, root_);
  EXPECT_NE(o.status, 0);
  const auto at = o.err.find("evodyn: stopped by SIGTERM after generation ");
  ASSERT_NE(at, std::string::npos) << o.err;
  EXPECT_NE(o.err.find("continue with: evodyn evolve --resume " + dir.string(), at), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("stopped answering"), std::string::npos) << o.err;
  EXPECT_TRUE(evodyn::testing::temporary_files(dir).empty());
  expect_resume_in_one_process_matches_whole(dir);
}

// Two "hosts" on one machine: rank 0 runs in folder a, rank 1 in folder b, and the config names
// a body file relative to each rank's folder.
CliOutcome MpiRuns::run_on_two_hosts(const std::vector<std::string>& evodyn_args) {
  std::vector<std::string> mpmd = {"--oversubscribe", "--mca", "btl", "self,vader", "-n", "1", "-wdir",
                                   (root_ / "a").string(), EVODYN_BINARY};
  mpmd.insert(mpmd.end(), evodyn_args.begin(), evodyn_args.end());
  mpmd.insert(mpmd.end(), {":", "-n", "1", "-wdir", (root_ / "b").string(), EVODYN_BINARY});
#ifdef EVODYN_MPIRUN
  return evodyn::testing::wait_for_cli(
      evodyn::testing::spawn_program(EVODYN_MPIRUN, mpmd, root_ / "stdout", root_ / "stderr"), root_);
#else
  return {};
#endif
}

TEST_F(MpiRuns, ARankWhoseBodyDiffersIsRefusedNamingItsHostAndTheFile) {
  const std::string body = evodyn::read_file(std::string(EVODYN_SOURCE_DIR) + "/mjcf/chemotaxis.xml");
  for (const char* host : {"a", "b"}) fs::create_directories(root_ / host);
  std::ofstream(root_ / "a" / "agent.xml") << body;
  // The same world with a wider patch: another compiled model, so another fingerprint.
  std::string edited = body;
  const std::string patch = R"(<numeric name="patch_radius" data="10"/>)";
  ASSERT_NE(edited.find(patch), std::string::npos);
  edited.replace(edited.find(patch), patch.size(), R"(<numeric name="patch_radius" data="12"/>)");
  std::ofstream(root_ / "b" / "agent.xml") << edited;

  auto args = chemotaxis_args(root_ / "run", 2);
  args.insert(args.end(), {"--set", "task.model=agent.xml"});
  const CliOutcome o = run_on_two_hosts(args);
  EXPECT_NE(o.status, 0);
  EXPECT_NE(o.err.find("evodyn: error: rank 1 (pid "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("task.model = agent.xml is not the file rank 0 read on host"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(root_ / "run" / "log.csv"));
}

TEST_F(MpiRuns, ARankMissingTheBodyFileIsOneErrorNamingItsHost) {
  for (const char* host : {"a", "b"}) fs::create_directories(root_ / host);
  std::ofstream(root_ / "a" / "agent.xml") << evodyn::read_file(std::string(EVODYN_SOURCE_DIR) + "/mjcf/chemotaxis.xml");
  auto args = chemotaxis_args(root_ / "run", 2);
  args.insert(args.end(), {"--set", "task.model=agent.xml"});
  const CliOutcome o = run_on_two_hosts(args);
  EXPECT_NE(o.status, 0);
  const auto at = o.err.find("evodyn: error: rank 1 (pid ");
  ASSERT_NE(at, std::string::npos) << o.err;
  const std::string line = o.err.substr(at, o.err.find('\n', at) - at);
  EXPECT_NE(line.find(" on host "), std::string::npos) << line;
  EXPECT_NE(line.find("agent.xml"), std::string::npos) << line;
  EXPECT_FALSE(fs::exists(root_ / "run" / "log.csv"));
}

}  // namespace
