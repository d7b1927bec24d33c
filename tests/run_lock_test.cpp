// RunFolderLock: a held run folder refuses a second holder (flock is per open file, so a second
// hold in the same process conflicts too), names the holder's process, and is free again once
// the holder lets go.
#include <gtest/gtest.h>
#include <unistd.h>

#include <optional>
#include <string>

#include "evodyn/base/error.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/run/run_lock.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

TEST(RunFolderLock, ASecondHolderIsRefusedNamingTheFirstUntilItLetsGo) {
  const testing::ScratchFolder scratch;
  std::optional<RunFolderLock> first(scratch.path());
  EXPECT_EQ(read_file(scratch.path() / ".evodyn.lock"), std::to_string(::getpid()) + "\n");
  try {
    const RunFolderLock second(scratch.path());
    FAIL() << "a held folder was held twice";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("another evodyn is running this run (process " + std::to_string(::getpid()) + ")"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("--resume " + scratch.path().string()), std::string::npos) << message;
  }
  first.reset();
  EXPECT_NO_THROW(RunFolderLock again(scratch.path()));
}

TEST(RunFolderLock, AFolderThatCannotHoldTheLockFileIsAnError) {
  const testing::ScratchFolder scratch;
  EXPECT_THROW(RunFolderLock(scratch.path() / "missing"), Error);
}

}  // namespace
}  // namespace evodyn
