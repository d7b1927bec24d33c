// `evodyn analyze gait` and `evodyn body` end to end, through the built CLI.
#include <gtest/gtest.h>

#include <filesystem>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/genome/encoding.hpp"
#include "evodyn/io/genome_file.hpp"
#include "evodyn/io/plot.hpp"
#include "evodyn/eval/task.hpp"
#include "support/cli_runner.hpp"
#include "support/experiments.hpp"
#include "support/genome_files.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

class GaitCli : public testing::CliTest {
 protected:
  // A random walker genome saved like best.json.
  fs::path random_walker_genome() {
    return testing::write_genome_file(root_ / "best.json", testing::random_genome(testing::defaults("walker"), 11));
  }
};

TEST_F(GaitCli, AnalyzeGaitPrintsTheAgreedJson) {
  const fs::path genome = random_walker_genome();
  const fs::path png = root_ / "gait.png";
  const testing::CliOutcome r = run("analyze gait --genome " + genome.string() + " --duration 40 --seed 3 --json --diagram " +
                           png.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"speed", "step_frequency", "duty_factor", "phases", "tripod", "tripod_tolerance", "distance"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["phases"].size(), 6u);
  EXPECT_TRUE(j["tripod"].is_boolean());
  EXPECT_DOUBLE_EQ(j["transient"].get<double>(), 10.0);  // a quarter of the walk
  if (gnuplot_available()) EXPECT_TRUE(fs::exists(png));
  // Same seed, same walk.
  EXPECT_EQ(run("analyze gait --genome " + genome.string() + " --duration 40 --seed 3 --json").out,
            r.out);
}

TEST_F(GaitCli, ManyWalksReportTheFirstAndTallyAll) {
  const fs::path genome = random_walker_genome();
  const std::string walk = "analyze gait --genome " + genome.string() + " --duration 30 --seed 4 --json";
  const testing::CliOutcome one = run(walk);
  const testing::CliOutcome many = run(walk + " --walks 4");
  ASSERT_EQ(many.status, 0) << many.err;
  auto j = nlohmann::json::parse(many.out);
  const auto tally = j["walks"];
  EXPECT_EQ(tally["count"], 4);
  EXPECT_LE(tally["stable_tripod"].get<int>(), std::min(tally["tripod"].get<int>(), tally["without_falls"].get<int>()));
  EXPECT_LE(tally["speed"]["min"].get<double>(), j["speed"].get<double>());
  EXPECT_GE(tally["speed"]["max"].get<double>(), j["speed"].get<double>());
  EXPECT_LT(tally["speed"]["min"].get<double>(), tally["speed"]["max"].get<double>()) << "the walks must differ";
  j.erase("walks");
  EXPECT_EQ(j, nlohmann::json::parse(one.out)) << "the first of many walks is the single walk";
  const testing::CliOutcome none = run(walk + " --walks 0");
  EXPECT_NE(none.status, 0);
  EXPECT_EQ(none.err.rfind("evodyn: error: --walks", 0), 0u) << none.err;
}

TEST_F(GaitCli, AnalyzeGaitWalksAGeneratedBody) {
  const fs::path genome = random_walker_genome();
  const fs::path body = root_ / "eight.xml";
  ASSERT_EQ(run("body --legs 4 --out " + body.string()).status, 0);
  const testing::CliOutcome r = run("analyze gait --genome " + genome.string() + " --model " + body.string() +
                           " --duration 30 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["phases"].size(), 8u);
  EXPECT_TRUE(j["tripod"].is_null());  // only defined for six legs
}

TEST_F(GaitCli, BadBodyOptionsFailWithOneLine) {
  const fs::path out = root_ / "x.xml";
  const std::vector<std::string> bad{"--legs 0", "--leg-length -2", "--from " + (root_ / "missing.xml").string()};
  for (const std::string& options : bad) {
    const testing::CliOutcome r = run("body " + options + " --out " + out.string());
    EXPECT_EQ(r.status, 1) << options << ": " << r.err;
    EXPECT_EQ(r.err.rfind("evodyn: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(GaitCli, AnalyzeGaitRejectsOtherTasks) {
  const fs::path path =
      testing::write_genome_file(root_ / "chemo.json", testing::random_genome(testing::defaults("chemotaxis"), 1));
  const testing::CliOutcome r = run("analyze gait --genome " + path.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("needs a walker, walker3d or leg genome"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace evodyn
