// A chemotaxis experiment with body genes end to end through the CLI: evolve reports the bodies it
// builds and writes the genes into best.json, `evodyn info` lists them, `evodyn body
// --from-genome` writes the genome's body as MJCF, score, replay and analyze play the genome on
// that body (the same numbers as its network on the written file, others than on the shipped
// body), and bad input is one line.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "evodyn/base/read_file.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "support/body_gene_configs.hpp"
#include "support/cli_runner.hpp"
#include "support/genome_files.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

constexpr const char* kBudget = R"(
[ga]
total_trials = 160
population_size = 20
[run]
rescore_draws = 2
final_candidates = 2
selection_draws = 2
)";

class ChemotaxisBodyGenesCli : public testing::CliTest {
 protected:
  // The genome's network alone, on the MJCF `model`: no body genes, 24 parameters.
  fs::path without_genes(const nlohmann::json& best, const std::string& model, const std::string& name) {
    nlohmann::json plain = best;
    for (const char* key : {"parameters", "parameter_names", "intervals"}) plain[key].erase(plain[key].begin() + 24, plain[key].end());
    plain["bits"] = best["bits"].get<std::string>().substr(0, 96);
    plain["config"].erase("body.genes.sensor_angle");
    plain["config"].erase("body.genes.motor_offset");
    plain["config"]["task.model"] = model;
    write_file_atomically(root_ / name, plain.dump());
    return root_ / name;
  }
  std::string score(const fs::path& genome) {
    const auto o = run("score --json --draws 2 --genome " + genome.string());
    EXPECT_EQ(o.status, 0) << o.err;
    return o.status == 0 ? nlohmann::json::parse(o.out)["mean"].dump() : "failed";
  }
};

TEST_F(ChemotaxisBodyGenesCli, TheEvolvedGenomeIsPlayedOnItsOwnBody) {
  const auto evolved = run({"evolve", "--config", config(std::string(testing::kChemotaxisBodyGenes) + kBudget).string(),
                            "--threads", "2", "--out", (root_ / "run").string()});
  ASSERT_EQ(evolved.status, 0) << evolved.err;
  EXPECT_NE(evolved.err.find("  bodies "), std::string::npos) << "the progress line counts the bodies\n" << evolved.err;
  EXPECT_NE(evolved.err.find(" cached ("), std::string::npos) << evolved.err;
  const fs::path best_path = root_ / "run" / "best.json";
  const nlohmann::json best = nlohmann::json::parse(read_file(best_path));
  const auto names = best["parameter_names"].get<std::vector<std::string>>();
  const auto values = best["parameters"].get<std::vector<double>>();
  ASSERT_EQ(names.size(), 26u);
  EXPECT_EQ(names[24], "body.sensor_angle");
  EXPECT_EQ(names[25], "body.motor_offset");
  EXPECT_GE(values[24], 0.1745);
  EXPECT_LT(values[24], 1.5707963);
  EXPECT_GE(values[25], 1.0);
  EXPECT_LT(values[25], 5.0);
  EXPECT_EQ(best["config"]["body.genes.motor_offset"], nlohmann::json({1.0, 5.0}));

  const auto info = run("info --genome " + best_path.string());
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("body gene   body.sensor_angle in [0.1745,1.5707963], 4 bits"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("body gene   body.motor_offset in [1.0,5.0], 4 bits"), std::string::npos) << info.out;

  const fs::path written = root_ / "evolved.xml";
  const auto body = run("body --from-genome " + best_path.string() + " --out " + written.string());
  ASSERT_EQ(body.status, 0) << body.err;
  EXPECT_NE(body.out.find("chemotaxis agent with sensor_angle "), std::string::npos) << body.out;
  const ModelPtr model = load_model(written.string());
  const double* left = model->site_pos + 3 * mj_name2id(model.get(), mjOBJ_SITE, "sensor_left");
  EXPECT_NEAR(std::atan2(left[1], left[0]), values[24], 1e-12);
  EXPECT_NEAR(std::hypot(left[0], left[1]), 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(model->site_pos[3 * mj_name2id(model.get(), mjOBJ_SITE, "motor_right") + 1], -values[25]);

  // The genome's numbers are its network's on the written body, not on the shipped one.
  const fs::path on_written = without_genes(best, written.string(), "on_written.json");
  const fs::path on_shipped = without_genes(best, "chemotaxis.xml", "on_shipped.json");
  const std::string genome_score = score(best_path);
  EXPECT_EQ(genome_score, score(on_written));
  EXPECT_NE(genome_score, score(on_shipped));
  auto replay_summary = [&](const fs::path& genome, const std::string& out) {
    const auto o = run("replay --genome " + genome.string() + " --out " + (root_ / out).string());
    EXPECT_EQ(o.status, 0) << o.err;
    return read_file(root_ / out / "summary.json");
  };
  const std::string replayed = replay_summary(best_path, "replay");
  EXPECT_EQ(replayed, replay_summary(on_written, "replay_written"));
  EXPECT_NE(replayed, replay_summary(on_shipped, "replay_shipped"));
  auto behavior = [&](const fs::path& genome) {
    const auto o = run("analyze behavior --json --genome " + genome.string());
    EXPECT_EQ(o.status, 0) << o.err;
    nlohmann::json report = nlohmann::json::parse(o.out);
    report.erase("genome");  // the file's own name
    return report.dump();
  };
  const std::string analysed = behavior(best_path);
  EXPECT_EQ(analysed, behavior(on_written));
  EXPECT_NE(analysed, behavior(on_shipped));
  // The clamped network never moves: the genome's network is read without its genes.
  const auto clamp = run("analyze clamp --json --sweep --genome " + best_path.string());
  ASSERT_EQ(clamp.status, 0) << clamp.err;
  EXPECT_EQ(clamp.out, run("analyze clamp --json --sweep --genome " + on_shipped.string()).out);
}

TEST_F(ChemotaxisBodyGenesCli, OneAndTwoThreadsWriteTheSameRun) {
  const std::string genes = config(std::string(testing::kChemotaxisBodyGenes) + kBudget).string();
  for (const char* threads : {"1", "2"}) {
    const auto o = run({"evolve", "--config", genes, "--threads", threads, "--out", (root_ / threads).string(), "--quiet"});
    ASSERT_EQ(o.status, 0) << o.err;
  }
  for (const char* file : {"best.json", "structures.json", "dpe.log"})
    EXPECT_EQ(read_file(root_ / "1" / file), read_file(root_ / "2" / file)) << file;
}

TEST_F(ChemotaxisBodyGenesCli, BadInputIsOneLine) {
  // A genome file edited past the body's rim: no command plays or writes that body.
  GenomeRecord past_rim = testing::random_genome(testing::chemotaxis_with_body_genes(), 3);
  past_rim.parameters.back() = 7.0;
  const fs::path past_rim_file = testing::write_genome_file(root_ / "past_rim.json", past_rim);
  const auto written = run("body --from-genome " + past_rim_file.string() + " --out " + (root_ / "past.xml").string());
  EXPECT_EQ(written.status, 1);
  EXPECT_TRUE(testing::one_line(written.err)) << written.err;
  EXPECT_NE(written.err.find("motor_offset: must be at most the body radius of chemotaxis.xml (5), got 7"),
            std::string::npos)
      << written.err;
  EXPECT_FALSE(fs::exists(root_ / "past.xml"));
  const auto replayed = run("replay --genome " + past_rim_file.string() + " --out " + (root_ / "past_replay").string());
  EXPECT_EQ(replayed.status, 1);
  EXPECT_TRUE(testing::one_line(replayed.err)) << replayed.err;
  EXPECT_NE(replayed.err.find("motor_offset 7: motor_offset: must be at most the body radius"), std::string::npos)
      << replayed.err;

  const auto unknown = run({"evolve", "--config",
                            config("[task]\nname = \"chemotaxis\"\n[body.genes]\nleg_length = [10.0, 20.0]\n").string(),
                            "--out", (root_ / "bad").string(), "--quiet"});
  EXPECT_EQ(unknown.status, 1);
  EXPECT_TRUE(testing::one_line(unknown.err)) << unknown.err;
  EXPECT_NE(unknown.err.find("config.toml: body.genes.leg_length: unknown key"), std::string::npos) << unknown.err;
  EXPECT_FALSE(fs::exists(root_ / "bad" / "config.toml"));

  const auto too_far = run({"evolve", "--config",
                            config("[task]\nname = \"chemotaxis\"\n[body.genes]\nmotor_offset = [1.0, 6.0]\n").string(),
                            "--out", (root_ / "far").string(), "--quiet"});
  EXPECT_EQ(too_far.status, 1);
  EXPECT_TRUE(testing::one_line(too_far.err)) << too_far.err;
  EXPECT_NE(too_far.err.find("config.toml: body.genes.motor_offset: must be at most the body radius"), std::string::npos)
      << too_far.err;

  const auto angle = run({"info", "--config", config("[task]\nname = \"chemotaxis\"\n[body.genes]\nsensor_angle = [0.5, 2.0]\n").string()});
  EXPECT_EQ(angle.status, 1);
  EXPECT_TRUE(testing::one_line(angle.err)) << angle.err;
  EXPECT_NE(angle.err.find("config.toml: body.genes.sensor_angle: the sensor angle must be at most pi/2"), std::string::npos)
      << angle.err;

  const auto plain = run({"evolve", "--config",
                          config(std::string("[task]\nname = \"chemotaxis\"\nduration = 10.0\nstart_count = 2\n") + kBudget).string(),
                          "--out", (root_ / "plain").string(), "--quiet"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const auto no_genes =
      run("body --from-genome " + (root_ / "plain" / "best.json").string() + " --out " + (root_ / "plain.xml").string());
  EXPECT_EQ(no_genes.status, 1);
  EXPECT_TRUE(testing::one_line(no_genes.err)) << no_genes.err;
  EXPECT_NE(no_genes.err.find("best.json: the genome has no body genes: its body is task.model = chemotaxis.xml"),
            std::string::npos)
      << no_genes.err;
  EXPECT_FALSE(fs::exists(root_ / "plain.xml"));
}

}  // namespace
}  // namespace evodyn
