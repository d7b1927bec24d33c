// `evodyn replay` on leg and walker genomes: the trace CSV has one row per step and
// the columns the README promises, and the summary matches the trace.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/io/genome_file.hpp"
#include "evodyn/eval/task.hpp"
#include "support/cli_runner.hpp"
#include "support/experiments.hpp"
#include "support/genome_files.hpp"
#include "support/random_params.hpp"

namespace evodyn {
namespace {

std::filesystem::path write_genome(const std::string& task_name, const std::filesystem::path& dir) {
  Config config = testing::defaults(task_name);
  config.set("task.duration", 20.0);
  const auto specs = find_task_kind(testing::test_tasks(), task_name).parameters(config);
  const std::size_t bits = make_encoding(config, specs).bit_count();
  return testing::write_genome_file(dir / (task_name + ".json"), config, testing::random_params(specs, 5), Bits(bits, 0));
}

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class WalkerReplay : public testing::CliTest {};

TEST_F(WalkerReplay, WritesOneTraceRowPerStep) {
  for (const std::string task : {"leg", "walker"}) {
    const auto genome = write_genome(task, root_);
    const auto out = root_ / (task + "_replay");
    const auto replay = run({"replay", "--genome", genome.string(), "--out", out.string(), "--start", "-0.95", "--lesion"});
    ASSERT_EQ(replay.status, 0) << replay.err;
    const auto rows = lines_of(out / "trace_0.csv");
    ASSERT_EQ(rows.size(), 1u + 201u) << "header + the start + 200 steps of 0.1";
    const std::string& header = rows.front();
    EXPECT_EQ(header.rfind("time,body_x,body_velocity,stable,angle_", 0), 0u) << header;
    const std::string last = task == "leg" ? "R1.inter_b" : "R3.inter_b";
    for (const std::string column : {"out_", "state_", "input_"})
      EXPECT_NE(header.find(column + last), std::string::npos) << header;
    const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
    EXPECT_EQ(summary["lesion"], true);
    EXPECT_EQ(summary["walks"][0]["sensors"], false);
    // --start -0.95: every leg at 95% of its full backward angle (-pi/6).
    for (double angle : summary["walks"][0]["start_angles"]) EXPECT_NEAR(angle, -0.95 * 0.5235987756, 1e-9);
  }
}

}  // namespace
}  // namespace evodyn
