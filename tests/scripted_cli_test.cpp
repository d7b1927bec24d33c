// `evodyn analyze scripted` end to end: the planar insect by default, the 3-D insect by --task or
// by a config (whose keys reach the walk), and one-line errors for what it cannot walk.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"

namespace evodyn {
namespace {

class ScriptedCli : public testing::CliTest {
 protected:
  nlohmann::json walk_json(const std::string& arguments) {
    const testing::CliOutcome r = run("analyze scripted --period 6 --duty 0.5 --duration 30 --json " + arguments);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
  }
};

TEST_F(ScriptedCli, WalksThePlanarInsectByDefaultAndThe3dInsectOnRequest) {
  const nlohmann::json planar = walk_json("");
  EXPECT_EQ(planar.at("task"), "walker");
  EXPECT_EQ(planar.at("model"), "insect.xml");
  EXPECT_EQ(planar.at("fallen_stance"), "hold");
  EXPECT_FALSE(planar.contains("physical"));
  const nlohmann::json physical = walk_json("--task walker3d");
  EXPECT_EQ(physical.at("task"), "walker3d");
  EXPECT_EQ(physical.at("grid_points"), 1);
  ASSERT_TRUE(physical.contains("physical"));
  EXPECT_GT(physical.at("physical").at("slip").get<double>(), 0.0);
  EXPECT_NE(planar.at("distance"), physical.at("distance"));
}

TEST_F(ScriptedCli, AConfigsKeysAndSetsReachThe3dWalk) {
  const nlohmann::json shipped = walk_json("--config " + std::string(EVODYN_SOURCE_DIR) + "/configs/walker3d.toml");
  const nlohmann::json no_double_stance = walk_json("--config " + std::string(EVODYN_SOURCE_DIR) +
                                                    "/configs/walker3d.toml --set task.min_double_stance=0");
  EXPECT_EQ(shipped.at("task"), "walker3d");
  EXPECT_NE(shipped.at("distance"), no_double_stance.at("distance"));
  EXPECT_EQ(walk_json("--task walker3d").at("distance"), shipped.at("distance"));  // the config keeps the defaults
}

TEST_F(ScriptedCli, WhatItCannotWalkIsOneLine) {
  const testing::CliOutcome chemotaxis =
      run("analyze scripted --config " + std::string(EVODYN_SOURCE_DIR) + "/configs/chemotaxis.toml");
  EXPECT_EQ(chemotaxis.status, 1);
  EXPECT_TRUE(testing::one_line(chemotaxis.err)) << chemotaxis.err;
  EXPECT_NE(chemotaxis.err.find("(task walker or walker3d), not task chemotaxis"), std::string::npos) << chemotaxis.err;
  const testing::CliOutcome fallen = run("analyze scripted --task walker3d --fallen-stance slide --period 6");
  EXPECT_EQ(fallen.status, 1);
  EXPECT_TRUE(testing::one_line(fallen.err)) << fallen.err;
  EXPECT_NE(fallen.err.find("--fallen-stance"), std::string::npos) << fallen.err;
  const testing::CliOutcome unknown = run("analyze scripted --task walker3d --set task.no_such_key=1 --period 6");
  EXPECT_EQ(unknown.status, 1);
  EXPECT_NE(unknown.err.find("task.no_such_key"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace evodyn
