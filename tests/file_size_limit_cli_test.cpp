// A file-size limit (RLIMIT_FSIZE, as `ulimit -f`; a full disk fails the same write the same
// way) hit while evodyn writes: one line naming the file and the system's reason, a non-zero
// exit, no temporary left, and for a run the previous checkpoint intact and resumable to the
// results of an uninterrupted run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "evodyn/base/read_file.hpp"
#include "evodyn/render/video_writer.hpp"
#include "support/cli_runner.hpp"
#include "support/experiments.hpp"
#include "support/genome_files.hpp"
#include "support/run_folders.hpp"

namespace {

namespace fs = std::filesystem;
using evodyn::testing::CliOutcome;

const std::string kDejong = std::string(EVODYN_SOURCE_DIR) + "/configs/dejong_f1.toml";

class FileSizeLimit : public evodyn::testing::CliTest {
 protected:
  void SetUp() override {
#if defined(__SANITIZE_THREAD__)
    // TSan's own runtime faults under a file-size limit (SIGBUS in its shadow memory while the
    // shared libraries initialise, before main); the release and ASan builds run these tests.
    GTEST_SKIP() << "ThreadSanitizer's runtime does not start under RLIMIT_FSIZE";
#endif
    CliTest::SetUp();
  }

  // Mutation keeps the population from converging: the run spends its whole budget of 20 generations.
  std::vector<std::string> evolve_args(const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"evolve", "--config", kDejong, "--set", "ga.total_trials=600", "--set",
                                     "ga.population_size=30", "--set", "ga.mutation_rate=0.02", "--set",
                                     "ga.maximum_bias=1", "--set", "run.rescore_draws=5", "--seed", "11",
                                     "--out", out.string(), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }

  std::uintmax_t checkpoint_size_after(std::int64_t generations) {
    const fs::path dir = root_ / ("paused" + std::to_string(generations));
    EXPECT_EQ(run(evolve_args(dir, {"--pause-after", std::to_string(generations)})).status, 0);
    return fs::file_size(dir / "checkpoint.json");
  }

  // The command failed with exactly one line naming `file` and the reason of EFBIG.
  void expect_one_line_naming(const CliOutcome& o, const fs::path& file) {
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_EQ(o.err.rfind("evodyn: error: " + file.string() + ": ", 0), 0u) << o.err;
    EXPECT_NE(o.err.find("File too large"), std::string::npos) << o.err;
  }

  fs::path write_genome() {
    // The single-sensor chemotaxis network: any parameters make frames.
    evodyn::Config config = evodyn::testing::defaults("chemotaxis");
    config.set("task.architecture", std::string("single5"));
    return evodyn::testing::write_genome_file(root_ / "genome.json", evodyn::testing::random_genome(config, 3));
  }

  std::vector<std::string> render_args(const fs::path& genome, const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", "--genome", genome.string(), "--out", out.string(), "--width", "96",
                                     "--height", "72", "--fps", "10", "--speed", "5", "--duration", "20"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
};

TEST_F(FileSizeLimit, ACheckpointPastTheLimitKeepsThePreviousOneResumable) {
  // The checkpoint grows by one history row a generation and is the largest file a run writes:
  // a limit between its sizes after 3 and 6 generations stops the run at one of generations 4-6.
  const std::uintmax_t limit = (checkpoint_size_after(3) + checkpoint_size_after(6)) / 2;
  const fs::path dir = root_ / "limited";
  const CliOutcome limited = evodyn::testing::run_cli_with_file_size_limit(evolve_args(dir), root_, limit);
  expect_one_line_naming(limited, dir / "checkpoint.json");
  EXPECT_TRUE(evodyn::testing::temporary_files(dir).empty());
  const auto checkpoint = nlohmann::json::parse(evodyn::read_file(dir / "checkpoint.json"));
  EXPECT_GE(checkpoint["history"].size(), 3u);
  EXPECT_LE(checkpoint["history"].size(), 6u);
  EXPECT_FALSE(fs::exists(dir / "result.json"));

  ASSERT_EQ(run(evolve_args(root_ / "whole")).status, 0);
  const CliOutcome resumed = run({"evolve", "--resume", dir.string(), "--quiet"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  evodyn::testing::expect_same_results(root_ / "whole", dir);
}

TEST_F(FileSizeLimit, AFramePastTheLimitStopsTheRenderNamingIt) {
  const fs::path out = root_ / "film";
  const CliOutcome o = evodyn::testing::run_cli_with_file_size_limit(
      render_args(write_genome(), out, {"--frames-every", "1", "--no-video"}), root_, 512);
  expect_one_line_naming(o, out / "frames" / "frame_00000.png");
  EXPECT_TRUE(evodyn::testing::temporary_files(out).empty());
  EXPECT_FALSE(fs::exists(out / "frames" / "frame_00000.png"));
  EXPECT_FALSE(fs::exists(out / "filmstrip.png"));
}

TEST_F(FileSizeLimit, AVideoPastTheLimitLeavesNoPartialVideo) {
  if (!evodyn::find_ffmpeg()) GTEST_SKIP() << "ffmpeg is not on PATH";
  const fs::path out = root_ / "film";
  const CliOutcome o = evodyn::testing::run_cli_with_file_size_limit(
      render_args(write_genome(), out, {"--frames-every", "0", "--filmstrip-frames", "0"}), root_, 2048);
  expect_one_line_naming(o, out / "video.mp4");
  EXPECT_TRUE(evodyn::testing::temporary_files(out).empty());
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
}

}  // namespace
