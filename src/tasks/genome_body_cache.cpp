#include "evodyn/tasks/genome_body_cache.hpp"

#include <cstdio>

namespace evodyn {

std::string BodyBuildNote::next(const BodyBuildCounts& now) const {
  std::lock_guard lock(mutex_);
  const auto built = now.built - noted_.built, reused = now.reused - noted_.reused;
  const double seconds = now.build_seconds - noted_.build_seconds;
  noted_ = now;
  char text[120];
  std::snprintf(text, sizeof text, "bodies %llu built, %llu cached (%.1f%%), %.3g s building",
                static_cast<unsigned long long>(built), static_cast<unsigned long long>(reused),
                built + reused ? 100.0 * static_cast<double>(reused) / static_cast<double>(built + reused) : 0.0,
                seconds);
  return text;
}

}  // namespace evodyn
