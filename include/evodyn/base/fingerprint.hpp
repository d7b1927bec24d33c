#pragma once
// A 64-bit FNV-1a digest of what a task reads from files (a compiled body, a fixed
// controller), kept in a run's checkpoint so that resuming or reusing the run can tell when
// those files changed under it. It guards against edits, not against tampering.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace evodyn {

class Fingerprint {
 public:
  Fingerprint& add(const void* data, std::size_t size);
  Fingerprint& add(std::span<const double> values) { return add(values.data(), values.size_bytes()); }
  std::string hex() const;  // 16 lower-case hex digits

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

}  // namespace evodyn
