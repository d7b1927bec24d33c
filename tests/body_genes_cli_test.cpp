// A body-gene experiment end to end through the CLI: evolve writes the genes into best.json,
// replay and analyze play the genome on its own body, `evodyn body --from-genome` writes that
// body as an MJCF file MuJoCo loads, and bad input is one line.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "evodyn/base/read_file.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "support/body_gene_configs.hpp"
#include "support/cli_runner.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

constexpr const char* kBudget = R"(
[ga]
total_trials = 80
population_size = 20
[run]
rescore_draws = 2
final_candidates = 2
selection_draws = 2
)";

class BodyGenesCli : public testing::CliTest {
 protected:
  // Evolves the short walker with leg length, hip spacing and hip range genes into root_/run.
  nlohmann::json evolve_best() {
    const auto o = run({"evolve", "--config", config(std::string(testing::kWalkerBodyGenes) + kBudget).string(),
                        "--threads", "2", "--out", (root_ / "run").string(), "--quiet"});
    EXPECT_EQ(o.status, 0) << o.err;
    return nlohmann::json::parse(read_file(root_ / "run" / "best.json"));
  }
};

TEST_F(BodyGenesCli, BestJsonCarriesTheGenesAndItsBodyIsWrittenAsLoadableMjcf) {
  const nlohmann::json best = evolve_best();
  const auto names = best["parameter_names"].get<std::vector<std::string>>();
  const auto values = best["parameters"].get<std::vector<double>>();
  ASSERT_EQ(names.size(), 53u);
  EXPECT_EQ(names[50], "body.leg_length");
  EXPECT_EQ(names[52], "body.hip_range");
  EXPECT_GE(values[50], 10.0);
  EXPECT_LT(values[50], 20.0);
  EXPECT_EQ(best["config"]["body.genes.hip_spacing"], nlohmann::json({8.0, 16.0}));

  const auto written = run("body --from-genome " + (root_ / "run" / "best.json").string() + " --out " +
                           (root_ / "evolved.xml").string());
  ASSERT_EQ(written.status, 0) << written.err;
  const ModelPtr model = load_model((root_ / "evolved.xml").string());
  const double* foot = model->body_pos + 3 * mj_name2id(model.get(), mjOBJ_BODY, "foot_R2");
  EXPECT_DOUBLE_EQ(std::hypot(foot[0], foot[1], foot[2]), values[50]);
  const int hip = mj_name2id(model.get(), mjOBJ_JOINT, "hip_L3");
  EXPECT_DOUBLE_EQ(model->jnt_range[2 * hip + 1], values[52]);
  const double* front = model->body_pos + 3 * mj_name2id(model.get(), mjOBJ_BODY, "leg_L1");
  const double* middle = model->body_pos + 3 * mj_name2id(model.get(), mjOBJ_BODY, "leg_L2");
  EXPECT_DOUBLE_EQ(front[0] - middle[0], values[51]);
}

TEST_F(BodyGenesCli, OneAndTwoThreadsWriteTheSameRun) {
  const std::string genes = config(std::string(testing::kWalkerBodyGenes) + kBudget).string();
  for (const char* threads : {"1", "2"}) {
    const auto o = run({"evolve", "--config", genes, "--threads", threads, "--out", (root_ / threads).string(), "--quiet"});
    ASSERT_EQ(o.status, 0) << o.err;
  }
  for (const char* file : {"best.json", "structures.json", "dpe.log"})
    EXPECT_EQ(read_file(root_ / "1" / file), read_file(root_ / "2" / file)) << file;
}

// Each command's numbers follow the genome's genes: the same controller on other genes (a copy of
// best.json with a longer leg and a wider hip range) replays, scores and analyses otherwise.
TEST_F(BodyGenesCli, ReplayScoreAndAnalyzePlayTheGenomeOnItsBody) {
  nlohmann::json best = evolve_best();
  ASSERT_LT(best["fitness"].get<double>(), 120.0 * 120.0) << "the evolved walker moves";
  best["parameters"][50] = 19.5;
  best["parameters"][52] = 0.65;
  write_file_atomically(root_ / "other_body.json", best.dump());
  std::map<std::string, std::vector<std::string>> outputs;  // replay summary, gait analysis, score
  for (const std::string genome : {"run/best.json", "other_body.json"}) {
    const std::string path = (root_ / genome).string();
    const auto replay = run("replay --genome " + path + " --out " + (root_ / (genome + ".replay")).string());
    ASSERT_EQ(replay.status, 0) << replay.err;
    const auto gait = run("analyze gait --json --genome " + path);
    ASSERT_EQ(gait.status, 0) << gait.err;
    const auto score = run("score --json --draws 2 --genome " + path);
    ASSERT_EQ(score.status, 0) << score.err;
    outputs[genome] = {read_file(root_ / (genome + ".replay") / "summary.json"), gait.out,
                       nlohmann::json::parse(score.out)["mean"].dump()};
  }
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NE(outputs["run/best.json"][k], outputs["other_body.json"][k]) << k;
}

TEST_F(BodyGenesCli, BadInputIsOneLine) {
  const auto unknown = run({"evolve", "--config", config("[task]\nname = \"walker\"\n[body.genes]\ntail = [1.0, 2.0]\n").string(),
                            "--out", (root_ / "bad").string(), "--quiet"});
  EXPECT_EQ(unknown.status, 1);
  EXPECT_TRUE(testing::one_line(unknown.err)) << unknown.err;
  EXPECT_NE(unknown.err.find("config.toml: body.genes.tail: unknown key"), std::string::npos) << unknown.err;
  EXPECT_FALSE(fs::exists(root_ / "bad" / "config.toml"));

  const auto plain = run({"evolve", "--config", config(std::string("[task]\nname = \"walker\"\nduration = 10.0\n") + kBudget).string(),
                          "--out", (root_ / "plain").string(), "--quiet"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const auto no_genes = run("body --from-genome " + (root_ / "plain" / "best.json").string() + " --out " +
                            (root_ / "plain.xml").string());
  EXPECT_EQ(no_genes.status, 1);
  EXPECT_TRUE(testing::one_line(no_genes.err)) << no_genes.err;
  EXPECT_NE(no_genes.err.find("best.json: the genome has no body genes"), std::string::npos) << no_genes.err;
  EXPECT_FALSE(fs::exists(root_ / "plain.xml"));

  const auto both = run("body --from-genome " + (root_ / "plain" / "best.json").string() + " --leg-length 12 --out " +
                        (root_ / "both.xml").string());
  EXPECT_NE(both.status, 0);
  EXPECT_NE(both.err.find("excludes"), std::string::npos) << both.err;
}

}  // namespace
}  // namespace evodyn
