// Fixed-seed runs whose results must not change when the code is reshaped: the digests were
// taken from the release before the task-model/episode split (chemotaxis and De Jong F2 on two
// threads). A change that alters them changes what every user's experiment computes; if it is
// meant to, say so and record the new digests with the reason.
#include <gtest/gtest.h>

#include <sstream>

#include "evodyn/base/fingerprint.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/run/evolution_run.hpp"
#include "support/experiments.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

std::string digest(const std::string& bytes) { return Fingerprint().add(bytes.data(), bytes.size()).hex(); }

// The log without its wall-time column, the one column allowed to differ.
std::string log_without_seconds(const std::filesystem::path& dir) {
  std::istringstream in(read_file(dir / "log.csv"));
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

struct GoldenRun {
  const char* name;
  const char* config;
  std::vector<const char*> settings;
  const char* log_digest;
  const char* best_digest;
};

class GoldenRuns : public ::testing::TestWithParam<GoldenRun> {};

TEST_P(GoldenRuns, GiveTheRecordedLogAndBest) {
  const GoldenRun& golden = GetParam();
  const testing::ScratchFolder scratch;
  Config config = testing::load_config(std::string(EVODYN_SOURCE_DIR) + "/configs/" + golden.config);
  config.set("run.seed", std::int64_t{3});
  for (const char* assignment : golden.settings) config.set_from_string(assignment);
  start_run(config, scratch / "run", testing::test_tasks(), {.threads = 2});
  EXPECT_EQ(digest(log_without_seconds(scratch / "run")), golden.log_digest);
  EXPECT_EQ(digest(read_file(scratch / "run" / "best.json")), golden.best_digest);
}

INSTANTIATE_TEST_SUITE_P(
    Recorded, GoldenRuns,
    ::testing::Values(GoldenRun{"chemotaxis",
                                "chemotaxis.toml",
                                {"ga.population_size=20", "ga.total_trials=60", "run.final_candidates=2",
                                 "run.selection_draws=3", "run.rescore_draws=5"},
                                "d0810ee4592ba368",
                                "2fb6dd9f9a0eae58"},
                      GoldenRun{"dejong_f2", "dejong_f2.toml", {"ga.total_trials=1500"}, "1cf013ff3acc9f65",
                                "8c4aa4266bb9d056"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace evodyn
