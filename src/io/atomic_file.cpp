#include "evodyn/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "evodyn/base/error.hpp"
#include "evodyn/base/pending_file.hpp"

namespace evodyn {
namespace {

// Removes the temporary and names the output and the system's reason (e.g. "File too large").
[[noreturn]] void fail(const std::filesystem::path& path, const std::filesystem::path& temp, const char* what,
                       int error) {
  ::unlink(temp.c_str());
  throw Error(path.string() + ": " + what + ": " + std::strerror(error));
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path temp = path.string() + ".tmp";
  const PendingFile pending(temp);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw Error(path.string() + ": cannot write: " + std::strerror(errno));
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      fail(path, temp, "cannot write", error);
    }
    written += static_cast<std::size_t>(n);
  }
  // fsync before rename: after a crash the name points at the old or the new file, never a torn one.
  // A full disk may only show here, or at close (delayed allocation, network file systems).
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    fail(path, temp, "cannot write", error);
  }
  if (::close(fd) != 0) fail(path, temp, "cannot write", errno);
  if (std::rename(temp.c_str(), path.c_str()) != 0) fail(path, temp, "cannot rename into place", errno);
}

void report_writes_past_file_size_limit() {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, nullptr);
}

void create_output_folder(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw Error(dir.string() + ": cannot create the output folder: " + error.message());
}

}  // namespace evodyn
