#pragma once
// A temporary being written: a file (a `.tmp` beside an output, a video ffmpeg is encoding) or a
// private folder of scratch files (gnuplot's script, data and drawing). While a PendingFile
// lives, its path is in a fixed table the second-signal handler reads without allocating, so a
// process ended by a second Ctrl-C leaves no temporary behind. The owner still removes it
// itself on every ordinary path.
#include <filesystem>

namespace evodyn {

enum class PendingKind { file, folder };

class PendingFile {
 public:
  explicit PendingFile(const std::filesystem::path& path, PendingKind kind = PendingKind::file);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

 private:
  int slot_ = -1;  // -1: the table was full or the path too long; the path is then not covered
};

// Unlinks every pending file, then empties and removes every pending folder (its files only: a
// scratch folder holds no subfolders); async-signal-safe (the second-signal handler calls it).
void remove_pending_files() noexcept;

}  // namespace evodyn
