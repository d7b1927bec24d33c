// `evodyn replay` and `evodyn analyze behavior` on a chemotaxis genome write what the
// renderer, the report scripts and the acceptance experiment read.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "evodyn/analysis/chemotaxis_behavior.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/io/plot.hpp"
#include "evodyn/replay/replay.hpp"
#include "evodyn/eval/task.hpp"
#include "support/cli_runner.hpp"
#include "support/experiments.hpp"
#include "support/genome_files.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

class ChemotaxisReplay : public testing::CliTest {
 protected:
  void SetUp() override {
    Config config = testing::defaults("chemotaxis");
    config.set("task.duration", 5.0);
    genome_path_ = testing::write_genome_file(root_ / "best.json", testing::random_genome(config, 4));
  }

  fs::path genome_path_;
};

TEST_F(ChemotaxisReplay, WritesSummaryTrajectoryAndFigure) {
  ReplayOptions options;
  options.out = root_ / "replay";
  options.random_starts = 3;
  options.seed = 9;
  fs::create_directories(options.out);
  replay_genome(evodyn::testing::read_genome(genome_path_), options);

  const auto summary = nlohmann::json::parse(read_file(options.out / "summary.json"));
  ASSERT_TRUE(summary["trials"].is_array());
  ASSERT_EQ(summary["trials"].size(), 3u);
  for (const auto& trial : summary["trials"]) {
    ASSERT_EQ(trial["start"].size(), 3u);
    for (const auto& v : trial["start"]) EXPECT_TRUE(v.is_number());
    EXPECT_GE(trial["final_distance"].get<double>(), 0.0);
  }
  EXPECT_TRUE(summary["success_fraction"].is_number());

  // One header line and one row per step (50 steps of 0.1) of each trial.
  std::ifstream csv(options.out / "trajectory.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("trial,time,x,y,heading,distance,intensity_sensor_left", 0), 0u);
  int rows = 0;
  std::string last;
  while (std::getline(csv, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 150);
  EXPECT_EQ(last.rfind("2,5,", 0), 0u);
  if (gnuplot_available()) EXPECT_GT(fs::file_size(options.out / "trajectories.png"), 1000u);
}

TEST_F(ChemotaxisReplay, ExplicitStartIsPlayedAsGiven) {
  ReplayOptions options;
  options.out = root_ / "explicit";
  options.starts = {{30.0, -40.0, 90.0}};
  fs::create_directories(options.out);
  replay_genome(evodyn::testing::read_genome(genome_path_), options);
  const auto summary = nlohmann::json::parse(read_file(options.out / "summary.json"));
  ASSERT_EQ(summary["trials"].size(), 1u);
  EXPECT_EQ(summary["trials"][0]["start"], nlohmann::json({30.0, -40.0, 90.0}));
}

TEST_F(ChemotaxisReplay, BehaviorAnalysisReportsTheSuccessFraction) {
  const auto analysis = run({"analyze", "behavior", "--json", "--starts", "4", "--genome", genome_path_.string()});
  ASSERT_EQ(analysis.status, 0) << analysis.err;
  const auto report = nlohmann::json::parse(analysis.out);
  EXPECT_EQ(report["trials"].size(), 4u);
  const double fraction = report["success_fraction"].get<double>();
  EXPECT_GE(fraction, 0.0);
  EXPECT_LE(fraction, 1.0);
  EXPECT_EQ(report["within_radius"].get<double>(), 20.0);
  EXPECT_TRUE(report["trials"][0]["near_patch"]["class"].is_string());
  EXPECT_EQ(report["criteria"]["reversal_turn_rate"].get<double>(), BehaviorCriteria{}.reversal_turn_rate);
}

TEST_F(ChemotaxisReplay, BehaviorCriteriaAreSetByNameAndABadOneIsOneLine) {
  const auto analysis = run({"analyze", "behavior", "--json", "--starts", "2", "--genome", genome_path_.string(),
                             "--criterion", "klinotaxis_reversal_rate=0.05", "--criterion", "far_distance=120"});
  ASSERT_EQ(analysis.status, 0) << analysis.err;
  const auto criteria = nlohmann::json::parse(analysis.out)["criteria"];
  EXPECT_EQ(criteria["klinotaxis_reversal_rate"].get<double>(), 0.05);
  EXPECT_EQ(criteria["far_distance"].get<double>(), 120.0);
  for (const auto& [bad, says] : std::vector<std::pair<std::string, std::string>>{
           {"speed=1", "unknown behaviour criterion 'speed'"},
           {"far_distance=0", "far_distance must be a positive number"},
           {"far_distance", "expected NAME=NUMBER"},
           {"far_distance=80px", "expected NAME=NUMBER"}}) {
    const auto refused = run({"analyze", "behavior", "--starts", "1", "--genome", genome_path_.string(),
                              "--criterion", bad});
    EXPECT_NE(refused.status, 0) << bad;
    EXPECT_NE(refused.err.find(says), std::string::npos) << refused.err;
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  }
}

}  // namespace
}  // namespace evodyn
