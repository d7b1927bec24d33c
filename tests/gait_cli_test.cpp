// `evodyn analyze gait` and `evodyn body` end to end, through the built CLI.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/genome/encoding.hpp"
#include "evodyn/io/genome_file.hpp"
#include "evodyn/io/plot.hpp"
#include "evodyn/eval/task.hpp"
#include "support/experiments.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string out;
};

// Runs the CLI with stderr folded into the captured output.
Result run_cli(const std::string& arguments) {
  const std::string command = std::string(EVODYN_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

class GaitCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("evodyn_gait_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A random walker genome saved like best.json.
  fs::path random_walker_genome() {
    Config config = evodyn::testing::defaults("walker");
    const auto task = evodyn::testing::make_task(config);
    const Encoding encoding = make_encoding(config, task->parameters());
    Rng rng(11);
    Bits bits(encoding.bit_count());
    for (auto& b : bits) b = rng.bit();
    std::vector<std::string> names;
    for (const auto& p : encoding.params()) names.push_back(p.name);
    const GenomeRecord record{config, bits, encoding.decode(bits), names, encoding.intervals()};
    const fs::path path = dir_ / "best.json";
    write_file_atomically(path, genome_to_json(record).dump());
    return path;
  }

  fs::path dir_;
};

TEST_F(GaitCli, AnalyzeGaitPrintsTheAgreedJson) {
  const fs::path genome = random_walker_genome();
  const fs::path png = dir_ / "gait.png";
  const Result r = run_cli("analyze gait --genome " + genome.string() + " --duration 40 --seed 3 --json --diagram " +
                           png.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"speed", "step_frequency", "duty_factor", "phases", "tripod", "tripod_tolerance", "distance"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["phases"].size(), 6u);
  EXPECT_TRUE(j["tripod"].is_boolean());
  EXPECT_DOUBLE_EQ(j["transient"].get<double>(), 10.0);  // a quarter of the walk
  EXPECT_TRUE(fs::exists(png) || !gnuplot_available());
  // Same seed, same walk.
  EXPECT_EQ(run_cli("analyze gait --genome " + genome.string() + " --duration 40 --seed 3 --json").out,
            r.out);
}

TEST_F(GaitCli, ManyWalksReportTheFirstAndTallyAll) {
  const fs::path genome = random_walker_genome();
  const std::string walk = "analyze gait --genome " + genome.string() + " --duration 30 --seed 4 --json";
  const Result one = run_cli(walk);
  const Result many = run_cli(walk + " --walks 4");
  ASSERT_EQ(many.status, 0) << many.out;
  auto j = nlohmann::json::parse(many.out);
  const auto tally = j["walks"];
  EXPECT_EQ(tally["count"], 4);
  EXPECT_LE(tally["stable_tripod"].get<int>(), std::min(tally["tripod"].get<int>(), tally["without_falls"].get<int>()));
  EXPECT_LE(tally["speed"]["min"].get<double>(), j["speed"].get<double>());
  EXPECT_GE(tally["speed"]["max"].get<double>(), j["speed"].get<double>());
  EXPECT_LT(tally["speed"]["min"].get<double>(), tally["speed"]["max"].get<double>()) << "the walks must differ";
  j.erase("walks");
  EXPECT_EQ(j, nlohmann::json::parse(one.out)) << "the first of many walks is the single walk";
  const Result none = run_cli(walk + " --walks 0");
  EXPECT_NE(none.status, 0);
  EXPECT_EQ(none.out.rfind("evodyn: error: --walks", 0), 0u) << none.out;
}

TEST_F(GaitCli, AnalyzeGaitWalksAGeneratedBody) {
  const fs::path genome = random_walker_genome();
  const fs::path body = dir_ / "eight.xml";
  ASSERT_EQ(run_cli("body --legs 4 --out " + body.string()).status, 0);
  const Result r = run_cli("analyze gait --genome " + genome.string() + " --model " + body.string() +
                           " --duration 30 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["phases"].size(), 8u);
  EXPECT_TRUE(j["tripod"].is_null());  // only defined for six legs
}

TEST_F(GaitCli, BadBodyOptionsFailWithOneLine) {
  const fs::path out = dir_ / "x.xml";
  const std::vector<std::string> bad{"--legs 0", "--leg-length -2", "--from " + (dir_ / "missing.xml").string()};
  for (const std::string& options : bad) {
    const Result r = run_cli("body " + options + " --out " + out.string());
    EXPECT_EQ(r.status, 1) << options << ": " << r.out;
    EXPECT_EQ(r.out.rfind("evodyn: error: ", 0), 0u) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(GaitCli, AnalyzeGaitRejectsOtherTasks) {
  Config config = evodyn::testing::defaults("chemotaxis");
  const auto task = evodyn::testing::make_task(config);
  const Encoding encoding = make_encoding(config, task->parameters());
  Bits bits(encoding.bit_count(), 0);
  const GenomeRecord record{config, bits, encoding.decode(bits), {}, encoding.intervals()};
  const fs::path path = dir_ / "chemo.json";
  write_file_atomically(path, genome_to_json(record).dump());
  const Result r = run_cli("analyze gait --genome " + path.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("needs a walker or leg genome"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace evodyn
