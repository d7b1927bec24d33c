#pragma once
// One process at a time in a run folder. A second evodyn that would run the same folder (a
// resume typed in another shell while the run goes on, a second reproduce.py over the same runs)
// would interleave its checkpoints with the first's; it is refused instead, naming the process
// that holds the folder. The hold is an flock on DIR/.evodyn.lock, which the system releases
// when the holder ends, however it ends (a crash or SIGKILL leaves nothing to clean up).
#include <filesystem>

namespace evodyn {

class RunFolderLock {
 public:
  // Throws Error naming `dir` and the holder's process id when another process holds it. On a
  // file system without flock the folder is not held (the run goes on, unprotected).
  explicit RunFolderLock(const std::filesystem::path& dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace evodyn
