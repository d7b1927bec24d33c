#include "evodyn/base/pending_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstring>

namespace evodyn {
namespace {

// One slot per file written at the same moment: the run's writer, a figure, a video, worker
// threads' rare writes. A handler may read a slot at any instant, so a slot's path is complete
// before `used` turns true and `used` turns false before the path is touched again.
constexpr int kSlots = 16;
struct Slot {
  std::atomic<bool> claimed{false};  // owned by a PendingFile
  std::atomic<bool> used{false};     // path is complete and may be unlinked
  bool folder = false;
  char path[PATH_MAX];
};
Slot slots[kSlots];

// opendir allocates, so the handler lists the folder with the raw getdents64 system call into a
// static buffer; unlinkat and rmdir are async-signal-safe.
void remove_folder(const char* path) noexcept {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  alignas(dirent64) static char buffer[4096];
  for (long n; (n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer)) > 0;) {
    for (long at = 0; at < n;) {
      const auto* entry = reinterpret_cast<const dirent64*>(buffer + at);
      const char* name = entry->d_name;
      const bool dots = name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'));
      if (!dots) ::unlinkat(fd, name, 0);
      at += entry->d_reclen;
    }
  }
  ::close(fd);
  ::rmdir(path);
}

}  // namespace

PendingFile::PendingFile(const std::filesystem::path& path, PendingKind kind) {
  const std::string& text = path.native();
  if (text.size() >= PATH_MAX) return;
  for (int k = 0; k < kSlots; ++k) {
    bool expected = false;
    if (!slots[k].claimed.compare_exchange_strong(expected, true)) continue;
    std::memcpy(slots[k].path, text.c_str(), text.size() + 1);
    slots[k].folder = kind == PendingKind::folder;
    slots[k].used.store(true);
    slot_ = k;
    return;
  }
}

PendingFile::~PendingFile() {
  if (slot_ < 0) return;
  slots[slot_].used.store(false);
  slots[slot_].claimed.store(false);
}

void remove_pending_files() noexcept {
  for (Slot& slot : slots)
    if (slot.used.load() && !slot.folder) ::unlink(slot.path);
  for (Slot& slot : slots)
    if (slot.used.load() && slot.folder) remove_folder(slot.path);
}

}  // namespace evodyn
