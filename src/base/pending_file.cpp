#include "evodyn/base/pending_file.hpp"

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
  char path[PATH_MAX];
};
Slot slots[kSlots];

}  // namespace

PendingFile::PendingFile(const std::filesystem::path& path) {
  const std::string& text = path.native();
  if (text.size() >= PATH_MAX) return;
  for (int k = 0; k < kSlots; ++k) {
    bool expected = false;
    if (!slots[k].claimed.compare_exchange_strong(expected, true)) continue;
    std::memcpy(slots[k].path, text.c_str(), text.size() + 1);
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
    if (slot.used.load()) ::unlink(slot.path);
}

}  // namespace evodyn
