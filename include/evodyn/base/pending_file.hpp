#pragma once
// A temporary file being written (a `.tmp` beside an output, a video ffmpeg is encoding).
// While a PendingFile lives, its path is in a fixed table the second-signal handler reads
// without allocating, so a process ended by a second Ctrl-C leaves no temporary behind.
// The owner still removes the file itself on every ordinary path.
#include <filesystem>

namespace evodyn {

class PendingFile {
 public:
  explicit PendingFile(const std::filesystem::path& path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

 private:
  int slot_ = -1;  // -1: the table was full or the path too long; the file is then not covered
};

// Unlinks every pending file; async-signal-safe (the second-signal handler calls it).
void remove_pending_files() noexcept;

}  // namespace evodyn
