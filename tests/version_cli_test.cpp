// `evodyn --version` names the build (version, commit, MuJoCo release) that result.json
// records too, and `evodyn` alone lists the commands, one line each. What the CLI prints must
// reach stdout: on a full disk it fails instead of exiting 0 over a cut-off output.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "evodyn/base/build_info.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using evodyn::testing::CliOutcome;

class Version : public evodyn::testing::CliTest {};

TEST_F(Version, NamesEvodynItsCommitAndMujoco) {
  const CliOutcome o = run("--version");
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out, std::string("evodyn ") + evodyn::evodyn_version() + " (commit " + evodyn::evodyn_commit() +
                       "), MuJoCo " + evodyn::mujoco_version() + "\n");
  EXPECT_STRNE(evodyn::evodyn_commit(), "");
  EXPECT_EQ(std::string(evodyn::mujoco_version()).rfind("2.", 0), 0u) << evodyn::mujoco_version();
}

TEST_F(Version, ResultJsonRecordsTheSameBuild) {
  const fs::path dir = root_ / "run";
  const CliOutcome o = run({"evolve", "--config", std::string(EVODYN_SOURCE_DIR) + "/configs/dejong_f1.toml", "--set",
                            "ga.population_size=10", "--set", "ga.total_trials=40", "--out", dir.string(), "--quiet"});
  ASSERT_EQ(o.status, 0) << o.err;
  const auto result = nlohmann::json::parse(evodyn::read_file(dir / "result.json"));
  EXPECT_EQ(result["build"], nlohmann::json({{"evodyn", evodyn::evodyn_version()},
                                             {"commit", evodyn::evodyn_commit()},
                                             {"mujoco", evodyn::mujoco_version()}}));
}

TEST_F(Version, NoArgumentsListsEveryCommandOnALineOfItsOwn) {
  const CliOutcome o = run(std::vector<std::string>{});
  EXPECT_EQ(o.status, 1);
  EXPECT_TRUE(o.err.empty()) << o.err;
  for (const char* command : {"evolve", "info", "score", "replay", "render", "body", "analyze behavior",
                              "analyze clamp", "analyze gait"}) {
    const auto at = o.out.find(std::string("\n  ") + command + " ");
    EXPECT_NE(at, std::string::npos) << command << " in:\n" << o.out;
  }
  EXPECT_NE(o.out.find("--version"), std::string::npos);
}

TEST_F(Version, StdoutOnAFullDeviceFailsInOneLine) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const pid_t pid = evodyn::testing::spawn_cli({"--version"}, "/dev/full", root_ / "stderr");
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_EQ(evodyn::read_file(root_ / "stderr"), "evodyn: error: stdout: cannot write: No space left on device\n");
}

}  // namespace
