// `evodyn evolve --out` refuses, before any work starts and naming the path, a folder a new run
// cannot own: a file, a path through a file, a folder holding another run's files. An empty
// folder, or one holding other files, is taken as it always was.
#include <gtest/gtest.h>

#include "evodyn/io/atomic_file.hpp"
#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using evodyn::testing::CliOutcome;

const std::string kDejong = std::string(EVODYN_SOURCE_DIR) + "/configs/dejong_f1.toml";

class RunFolder : public evodyn::testing::CliTest {
 protected:
  CliOutcome evolve(const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"evolve", "--config", kDejong, "--set", "ga.population_size=10", "--set",
                                     "ga.total_trials=40", "--out", out.string(), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }

  // Refused in one line that starts with the folder and says `what`; the folder is as it was.
  void expect_refused(const fs::path& out, const std::string& what) {
    const auto before = listing(out);
    const CliOutcome o = evolve(out);
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_EQ(o.err.rfind("evodyn: error: " + out.string() + ": ", 0), 0u) << o.err;
    EXPECT_NE(o.err.find(what), std::string::npos) << o.err;
    EXPECT_EQ(listing(out), before);
  }

  static std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    if (fs::is_directory(dir))
      for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(RunFolder, AFileIsRefused) {
  const fs::path file = root_ / "notes.txt";
  evodyn::write_file_atomically(file, "not a folder");
  expect_refused(file, "is a file, not a run folder");
}

TEST_F(RunFolder, APathThroughAFileIsRefusedNamingTheFile) {
  const fs::path file = root_ / "notes.txt";
  evodyn::write_file_atomically(file, "not a folder");
  expect_refused(file / "deeper" / "run", file.string() + " is a file");
}

TEST_F(RunFolder, AFolderHoldingARunIsRefusedPointingToResume) {
  const fs::path dir = root_ / "run";
  ASSERT_EQ(evolve(dir, {"--pause-after", "1"}).status, 0);
  expect_refused(dir, "continue it with --resume " + dir.string());
}

TEST_F(RunFolder, AFolderHoldingFilesOfARunWithoutACheckpointIsRefused) {
  for (const char* name : {"log.csv", "result.json", "best.json"}) {
    const fs::path dir = root_ / name;
    fs::create_directories(dir);
    evodyn::write_file_atomically(dir / name, "from another run\n");
    expect_refused(dir, std::string("already holds files of a run (") + name + ")");
  }
}

TEST_F(RunFolder, AnEmptyFolderOrOneWithOtherFilesIsTaken) {
  const fs::path empty = root_ / "empty";
  fs::create_directories(empty);
  EXPECT_EQ(evolve(empty).status, 0);
  EXPECT_TRUE(fs::exists(empty / "result.json"));
  const fs::path other = root_ / "other";
  fs::create_directories(other);
  evodyn::write_file_atomically(other / "README", "notes about the runs to come\n");
  EXPECT_EQ(evolve(other).status, 0);
  EXPECT_TRUE(fs::exists(other / "result.json"));
}

}  // namespace
