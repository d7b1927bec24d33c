#pragma once
// Runs the real `evodyn` binary (EVODYN_BINARY) from a test, in a scratch folder of
// its own, and captures its exit status, stdout and stderr.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "support/scratch.hpp"

extern char** environ;

namespace evodyn::testing {

struct CliOutcome {
  int status = -1;  // exit code, or -1 when a signal ended the process
  std::string out, err;
};

// A program's argv: storage for the strings and the pointers execve takes.
struct CliArgv {
  explicit CliArgv(const std::vector<std::string>& args, const std::string& program = EVODYN_BINARY) : storage(args) {
    storage.insert(storage.begin(), program);
    for (auto& a : storage) pointers.push_back(a.data());
    pointers.push_back(nullptr);
  }
  std::vector<std::string> storage;
  std::vector<char*> pointers;
};

// Starts the binary with `args`, stdout and stderr going to the given files; returns at once.
// SIGINT and SIGTERM start at their default action, whatever the test runner ignores (a
// background job ignores SIGINT), so the tests that send them see what a user's shell sees.
inline pid_t spawn_program(const std::string& program, const std::vector<std::string>& args,
                           const std::filesystem::path& out, const std::filesystem::path& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  CliArgv argv(args, program);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, program.c_str(), &actions, &attributes, argv.pointers.data(), environ), 0);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// The evodyn binary, as spawn_program.
inline pid_t spawn_cli(const std::vector<std::string>& args, const std::filesystem::path& out,
                       const std::filesystem::path& err) {
  return spawn_program(EVODYN_BINARY, args, out, err);
}

inline CliOutcome wait_for_cli(pid_t pid, const std::filesystem::path& scratch) {
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(scratch / "stdout"), read_file(scratch / "stderr")};
}

// Runs the binary with `args` to completion in `scratch`, where its output is captured.
inline CliOutcome run_cli(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  return wait_for_cli(spawn_cli(args, scratch / "stdout", scratch / "stderr"), scratch);
}

// The same with no file of the child allowed past `bytes` (RLIMIT_FSIZE, as `ulimit -f`):
// a full disk without a full disk. posix_spawn cannot set a limit, so fork and exec; between
// them the child only calls async-signal-safe functions.
inline CliOutcome run_cli_with_file_size_limit(const std::vector<std::string>& args,
                                               const std::filesystem::path& scratch, rlim_t bytes) {
  const std::string out = (scratch / "stdout").string(), err = (scratch / "stderr").string();
  CliArgv argv(args);
  const pid_t pid = fork();
  if (pid == 0) {
    const rlimit limit{bytes, bytes};
    const int in = open("/dev/null", O_RDONLY);
    const int out_fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out_fd < 0 || err_fd < 0 || dup2(in, STDIN_FILENO) < 0 || dup2(out_fd, STDOUT_FILENO) < 0 ||
        dup2(err_fd, STDERR_FILENO) < 0 || setrlimit(RLIMIT_FSIZE, &limit) != 0)
      _exit(127);
    execve(EVODYN_BINARY, argv.pointers.data(), environ);
    _exit(127);
  }
  EXPECT_GT(pid, 0);
  return wait_for_cli(pid, scratch);
}

// Arguments separated by spaces (paths in tests have none).
inline std::vector<std::string> split_arguments(const std::string& arguments) {
  std::vector<std::string> args;
  std::istringstream in(arguments);
  for (std::string arg; in >> arg;) args.push_back(arg);
  return args;
}

// What the CLI promises for bad input: a message of one line.
inline bool one_line(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

// A fixture with a scratch folder of its own (root_) and a blocking run().
class CliTest : public ::testing::Test {
 protected:
  CliOutcome run(const std::vector<std::string>& args) { return run_cli(args, root_); }
  CliOutcome run(const std::string& arguments) { return run_cli(split_arguments(arguments), root_); }
  // An experiment config written into the scratch folder as config.toml (the name errors quote).
  std::filesystem::path config(const std::string& text) {
    write_file_atomically(root_ / "config.toml", text);
    return root_ / "config.toml";
  }

  ScratchFolder scratch_;
  const std::filesystem::path& root_ = scratch_.path();
};

}  // namespace evodyn::testing
