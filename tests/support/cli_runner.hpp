#pragma once
// Runs the real `evodyn` binary (EVODYN_BINARY) from a test, in a scratch folder of
// its own, and captures its exit status, stdout and stderr.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "evodyn/base/read_file.hpp"
#include "support/scratch.hpp"

extern char** environ;

namespace evodyn::testing {

struct CliOutcome {
  int status = -1;  // exit code, or -1 when a signal ended the process
  std::string out, err;
};

// Starts the binary with `args`, stdout and stderr going to the given files; returns at once.
inline pid_t spawn_cli(const std::vector<std::string>& args, const std::filesystem::path& out,
                       const std::filesystem::path& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> storage = args;
  storage.insert(storage.begin(), EVODYN_BINARY);
  std::vector<char*> argv;
  for (auto& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, EVODYN_BINARY, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Runs the binary with `args` to completion in `scratch`, where its output is captured.
inline CliOutcome run_cli(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  const pid_t pid = spawn_cli(args, scratch / "stdout", scratch / "stderr");
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(scratch / "stdout"), read_file(scratch / "stderr")};
}

// Arguments separated by spaces (paths in tests have none).
inline std::vector<std::string> split_arguments(const std::string& arguments) {
  std::vector<std::string> args;
  std::istringstream in(arguments);
  for (std::string arg; in >> arg;) args.push_back(arg);
  return args;
}

// A fixture with a scratch folder of its own (root_) and a blocking run().
class CliTest : public ::testing::Test {
 protected:
  CliOutcome run(const std::vector<std::string>& args) { return run_cli(args, root_); }
  CliOutcome run(const std::string& arguments) { return run_cli(split_arguments(arguments), root_); }

  ScratchFolder scratch_;
  const std::filesystem::path& root_ = scratch_.path();
};

}  // namespace evodyn::testing
