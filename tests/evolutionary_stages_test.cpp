// Evolutionary stages from behaviour: the rules on hand-made walks, and `evodyn analyze stages`
// on a run's lineage through the built CLI.
#include <gtest/gtest.h>

#include <filesystem>

#include "evodyn/analysis/evolutionary_stages.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/io/plot.hpp"
#include "support/cli_runner.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

GenerationWalks walked(double onsets, int falling, int stable_tripods, double distance = 100, int walks = 4) {
  GenerationWalks g;
  g.walks = walks;
  g.swing_onsets = onsets;
  g.walks_with_falls = falling;
  g.stable_tripods = stable_tripods;
  g.distance = distance;
  return g;
}

std::string hexapod_stage(GenerationWalks g) {
  std::vector<GenerationWalks> one{g};
  assign_stages(one, true);
  return one[0].stage;
}

TEST(EvolutionaryStages, HexapodStagesFollowTheirRules) {
  EXPECT_EQ(hexapod_stage(walked(1.9, 4, 0)), "push") << "fewer than two swing onsets per leg";
  EXPECT_EQ(hexapod_stage(walked(2.0, 2, 0)), "falling") << "half the walks fall";
  EXPECT_EQ(hexapod_stage(walked(8.0, 1, 1)), "stable") << "most walks stand, few are tripods";
  EXPECT_EQ(hexapod_stage(walked(8.0, 1, 2)), "stable") << "half the walks is not most";
  EXPECT_EQ(hexapod_stage(walked(8.0, 0, 3)), "tripod");
  EXPECT_EQ(hexapod_stage(walked(0.5, 0, 0)), "push") << "standing still never falls but does not step";
}

TEST(EvolutionaryStages, AHexapodSwingingEveryLegAtOnceIsAPronkOffThePapersPath) {
  GenerationWalks pronk = walked(8.0, 4, 0);
  pronk.in_phase = 3;
  EXPECT_EQ(hexapod_stage(pronk), kPronkStage) << "in phase in most walks";
  pronk.in_phase = 2;
  EXPECT_EQ(hexapod_stage(pronk), "falling") << "in phase in half the walks";
  std::vector<GenerationWalks> run{walked(0, 0, 0), walked(3, 4, 0), walked(5, 0, 0), walked(6, 0, 4), pronk};
  run.back().in_phase = 4;
  for (std::size_t g = 0; g < run.size(); ++g) run[g].generation = static_cast<std::int64_t>(g);
  assign_stages(run, true);
  const nlohmann::json j = stages_to_json(run, true);
  EXPECT_EQ(j["first"][kPronkStage], 4);
  EXPECT_TRUE(j["in_order"].get<bool>()) << "the pronk is not one of the paper's stages";
}

TEST(EvolutionaryStages, LegStagesCompareWithTheLastGeneration) {
  std::vector<GenerationWalks> run{walked(0, 0, 0, 20), walked(3, 0, 0, 60), walked(3, 0, 0, 91), walked(4, 0, 0, 100)};
  assign_stages(run, false);
  EXPECT_EQ(run[0].stage, "push");
  EXPECT_EQ(run[1].stage, "stepping");
  EXPECT_EQ(run[2].stage, "fine-tuned") << "at least 90% of the last generation's distance";
  EXPECT_EQ(run[3].stage, "fine-tuned");
}

TEST(EvolutionaryStages, TheSummaryNamesFirstGenerationsAndTheOrder) {
  std::vector<GenerationWalks> run{walked(0, 0, 0), walked(3, 4, 0), walked(5, 0, 0), walked(6, 0, 4)};
  for (std::size_t g = 0; g < run.size(); ++g) run[g].generation = static_cast<std::int64_t>(10 * g);
  assign_stages(run, true);
  nlohmann::json j = stages_to_json(run, true);
  EXPECT_EQ(j["first"]["push"], 0);
  EXPECT_EQ(j["first"]["falling"], 10);
  EXPECT_EQ(j["first"]["stable"], 20);
  EXPECT_EQ(j["first"]["tripod"], 30);
  EXPECT_TRUE(j["in_order"].get<bool>());
  std::swap(run[1].stage, run[2].stage);
  EXPECT_FALSE(stages_to_json(run, true)["in_order"].get<bool>()) << "stable before falling";
  run.pop_back();
  j = stages_to_json(run, true);
  EXPECT_TRUE(j["first"]["tripod"].is_null());
  EXPECT_FALSE(j["in_order"].get<bool>()) << "a stage never reached";
}

class StagesCli : public testing::CliTest {};

TEST_F(StagesCli, EveryAnalysedGenerationOfALineageGetsAStage) {
  const fs::path run_dir = root_ / "walker";
  const auto evolve = run("evolve --config " + std::string(EVODYN_SOURCE_DIR) +
                          "/configs/walker_reflexive.toml --set ga.population_size=6 --set ga.total_trials=24 "
                          "--set task.duration=10 --set run.rescore_draws=0 --set ga.structures_saved=2 "
                          "--set run.final_candidates=1 --quiet --threads 2 --out " + run_dir.string());
  ASSERT_EQ(evolve.status, 0) << evolve.err;
  const fs::path png = root_ / "stages.png";
  const auto r = run("analyze stages --run " + run_dir.string() + " --walks 2 --every 2 --json --figure " + png.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& rows = j["generations"];
  const auto lineage = nlohmann::json::parse(read_file(run_dir / "checkpoint.json"))["lineage"];
  ASSERT_GE(lineage.size(), 3u);
  const std::int64_t last = lineage.back()["generation"];
  std::vector<std::int64_t> analysed;  // every second generation, and the last
  for (std::int64_t g = 0; g <= last; g += 2) analysed.push_back(g);
  if (last % 2) analysed.push_back(last);
  ASSERT_EQ(rows.size(), analysed.size());
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(rows[k]["generation"], analysed[k]);
  for (const auto& row : rows) {
    EXPECT_TRUE(row["stage"] == "push" || row["stage"] == "falling" || row["stage"] == "stable" ||
                row["stage"] == "tripod") << row;
    EXPECT_EQ(row["walks"], 2);
  }
  EXPECT_EQ(j["task"], "walker");
  if (gnuplot_available()) EXPECT_TRUE(fs::exists(png));
  // The same lineage and seed give the same stages.
  EXPECT_EQ(run("analyze stages --run " + run_dir.string() + " --walks 2 --every 2 --json").out, r.out);
}

TEST_F(StagesCli, ARunWithoutALineageIsRefusedNamingItsCheckpoint) {
  const fs::path run_dir = root_ / "old";
  ASSERT_EQ(run("evolve --config " + std::string(EVODYN_SOURCE_DIR) +
                "/configs/walker_reflexive.toml --set ga.population_size=6 --set ga.total_trials=6 "
                "--set task.duration=5 --set run.rescore_draws=0 --set ga.structures_saved=2 "
                "--set run.final_candidates=1 --quiet --out " + run_dir.string()).status, 0);
  auto checkpoint = nlohmann::json::parse(read_file(run_dir / "checkpoint.json"));
  checkpoint.erase("lineage");
  write_file_atomically(run_dir / "checkpoint.json", checkpoint.dump());
  const auto r = run("analyze stages --run " + run_dir.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find((run_dir / "checkpoint.json").string() + ": no lineage"), std::string::npos) << r.err;
}

TEST_F(StagesCli, AChemotaxisRunIsRefused) {
  const fs::path run_dir = root_ / "chemotaxis";
  ASSERT_EQ(run("evolve --config " + std::string(EVODYN_SOURCE_DIR) +
                "/configs/chemotaxis.toml --set ga.population_size=10 --set ga.total_trials=10 "
                "--set task.duration=5 --set run.rescore_draws=0 --set ga.structures_saved=2 "
                "--set run.final_candidates=1 --quiet --out " + run_dir.string()).status, 0);
  const auto r = run("analyze stages --run " + run_dir.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("gait analysis needs a walker, walker3d or leg genome"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace evodyn
