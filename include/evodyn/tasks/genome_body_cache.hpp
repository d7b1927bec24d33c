#pragma once
// The bodies of the genomes of an experiment with body genes, whatever the task: identical gene
// values make an identical body, so bodies are cached by their gene values (a converged
// population compiles nothing), and what building them cost is counted for evolve's progress
// line. A body that cannot be built is EpisodeDiverged: the run gives the genome the worst error
// and counts it, as a simulation that blew up. Thread-safe; the task says how a body is built
// (tasks/walker/genome_bodies.hpp, tasks/chemotaxis/genome_bodies.hpp).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "evodyn/base/computed_cache.hpp"
#include "evodyn/eval/task.hpp"

namespace evodyn {

struct BodyBuildCounts {
  std::uint64_t built = 0;   // bodies made (template edit and compilation), failed ones included
  std::uint64_t reused = 0;  // bodies handed out from the cache
  double build_seconds = 0;  // spent making them, summed over threads
};

template <class Body>
class GenomeBodyCache {
 public:
  explicit GenomeBodyCache(std::size_t capacity) : cache_(capacity) {}

  // The body of these gene values: from the cache, else build(values, name) with name_of(values)
  // naming it; an Error of the build becomes EpisodeDiverged starting with that name.
  template <class NameOf, class Build>
  std::shared_ptr<const Body> get(std::span<const double> values, NameOf&& name_of, Build&& build) const {
    return cache_.get(std::vector<double>(values.begin(), values.end()), [&](const std::vector<double>& key) {
      const auto start = std::chrono::steady_clock::now();
      const std::string name = name_of(key);
      auto elapsed = [&] {
        const auto spent = std::chrono::steady_clock::now() - start;
        build_nanoseconds_ += static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(spent).count());
      };
      try {
        std::shared_ptr<const Body> body = std::make_shared<const Body>(build(key, name));
        elapsed();
        return body;
      } catch (const Error& e) {
        elapsed();
        const std::string what = e.what();
        throw EpisodeDiverged(what.rfind(name, 0) == 0 ? what : name + ": " + what);
      }
    });
  }

  BodyBuildCounts counts() const {
    const auto cached = cache_.counts();
    return {cached.misses, cached.hits, static_cast<double>(build_nanoseconds_.load()) * 1e-9};
  }

 private:
  mutable ComputedCache<std::vector<double>, Body> cache_;
  mutable std::atomic<std::uint64_t> build_nanoseconds_{0};
};

// A model's progress note about its genomes' bodies: what was built and reused since the last note.
class BodyBuildNote {
 public:
  // "bodies 12 built, 488 cached (97.6%), 0.0061 s building", for the counts since the last call.
  std::string next(const BodyBuildCounts& now) const;

 private:
  mutable std::mutex mutex_;
  mutable BodyBuildCounts noted_;
};

}  // namespace evodyn
