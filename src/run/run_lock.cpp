#include "evodyn/run/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

// The process id the holder wrote, or empty while it has not written it yet.
std::string holder_of(int fd) {
  char text[32] = {};
  const ssize_t got = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid(text, got > 0 ? static_cast<std::size_t>(got) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

// Best effort: the id only names the holder in a refused process's message; the hold works without it.
void name_holder(int fd) {
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0) return;
  if (::pwrite(fd, pid.data(), pid.size(), 0) < 0) return;
}

}  // namespace

RunFolderLock::RunFolderLock(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / ".evodyn.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(dir.string() + ": cannot hold the run folder: " + path.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    if (why != EWOULDBLOCK) return;  // no flock here: run as before, unprotected
    const std::string pid = holder_of(fd_);
    ::close(fd_);
    fd_ = -1;
    throw Error(dir.string() + ": another evodyn is running this run (process " + (pid.empty() ? "unknown" : pid) +
                "); wait for it to end or stop it, then continue with --resume " + dir.string());
  }
  name_holder(fd_);
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace evodyn
