// Runs on evodyn's earlier behaviour (the inclusive grid and the three other places where it
// differed from GAucsd) are byte-identical to runs made before GAucsd's behaviour became the
// default, and a genome saved then is read, and described, as it was evolved.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/base/fingerprint.hpp"
#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kConfigs = std::string(EVODYN_SOURCE_DIR) + "/configs/";

// The keys the earlier binary did not know, and the values that give its behaviour.
const std::vector<std::string> kEarlierBehaviour = {"encoding.grid=inclusive", "ga.dpe_counts=real",
                                                    "ga.elite_slot=random", "ga.stop_check=generation"};
const std::vector<std::string> kNewKeys = {"encoding.grid", "ga.dpe_counts", "ga.elite_slot", "ga.stop_check",
                                           "ga.report_interval"};

std::string digest(const std::string& text) { return evodyn::Fingerprint().add(text.data(), text.size()).hex(); }

std::string log_without_seconds(const fs::path& dir) {
  std::istringstream in(evodyn::read_file(dir / "log.csv"));
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// best.json as the earlier binary wrote it: the same file without the keys it did not know.
std::string best_without_new_keys(const fs::path& dir) {
  nlohmann::json best = nlohmann::json::parse(evodyn::read_file(dir / "best.json"));
  for (const auto& key : kNewKeys) best["config"].erase(key);
  return best.dump(2) + "\n";
}

class InclusiveGridCli : public evodyn::testing::CliTest {
 protected:
  void evolve(const std::string& config, std::vector<std::string> settings, const fs::path& out) {
    std::vector<std::string> args = {"evolve", "--config", kConfigs + config, "--seed", "7", "--threads", "1",
                                     "--out", out.string(), "--quiet"};
    for (const auto& s : kEarlierBehaviour) settings.push_back(s);
    for (const auto& s : settings) args.insert(args.end(), {"--set", s});
    const evodyn::testing::CliOutcome o = run(args);
    ASSERT_EQ(o.status, 0) << o.err;
  }
};

// The digests were taken from the same commands run by the binary of commit f3ae481, the last
// before GAucsd's grid (it knew none of kEarlierBehaviour's keys and needed no --set for them).
TEST_F(InclusiveGridCli, ChemotaxisIsByteIdenticalToTheEarlierBinary) {
  evolve("chemotaxis.toml",
         {"ga.population_size=20", "ga.total_trials=120", "ga.dpe_time_constant=2", "run.rescore_draws=4",
          "run.selection_draws=3", "run.final_candidates=2"},
         root_ / "run");
  EXPECT_EQ(digest(log_without_seconds(root_ / "run")), "acb8007b00a6c4a1");
  EXPECT_EQ(digest(best_without_new_keys(root_ / "run")), "6b4fd1b714e72821");
}

TEST_F(InclusiveGridCli, DeJongF1IsByteIdenticalToTheEarlierBinary) {
  evolve("dejong_f1.toml", {"ga.total_trials=3000"}, root_ / "run");
  EXPECT_EQ(digest(log_without_seconds(root_ / "run")), "67ee2d778346c897");
  EXPECT_EQ(digest(best_without_new_keys(root_ / "run")), "0d7035daea30207c");
}

TEST_F(InclusiveGridCli, AGenomeSavedBeforeTheGridKeyIsDescribedAsEvolvedOnTheInclusiveGrid) {
  ASSERT_EQ(run({"evolve", "--config", kConfigs + "dejong_f1.toml", "--set", "ga.total_trials=500", "--set",
                 "run.rescore_draws=2", "--out", (root_ / "run").string(), "--quiet"})
                .status,
            0);
  const fs::path best = root_ / "run" / "best.json", old = root_ / "old.json";
  evodyn::write_file_atomically(old, best_without_new_keys(root_ / "run"));

  const evodyn::testing::CliOutcome now = run({"info", "--genome", best.string()});
  ASSERT_EQ(now.status, 0) << now.err;
  EXPECT_NE(now.out.find("encoding.grid = \"gaucsd\""), std::string::npos) << now.out;
  EXPECT_EQ(now.out.find("note:"), std::string::npos) << now.out;

  const evodyn::testing::CliOutcome before = run({"info", "--genome", old.string()});
  ASSERT_EQ(before.status, 0) << before.err;
  EXPECT_NE(before.out.find("encoding.grid = \"inclusive\""), std::string::npos) << before.out;
  EXPECT_NE(before.out.find("names no encoding.grid"), std::string::npos) << before.out;

  const evodyn::testing::CliOutcome json = run({"info", "--genome", old.string(), "--json"});
  ASSERT_EQ(json.status, 0) << json.err;
  const auto legacy = nlohmann::json::parse(json.out).at("legacy_keys").get<std::vector<std::string>>();
  EXPECT_NE(std::find(legacy.begin(), legacy.end(), "encoding.grid"), legacy.end()) << json.out;
}

}  // namespace
