#include <numbers>

#include "evodyn/tasks/chemotaxis_analysis.hpp"

namespace evodyn {

std::vector<ChemotaxisStart> playback_starts(const ChemotaxisTask& task,
                                             const std::vector<std::vector<double>>& explicit_starts,
                                             int random_count, std::uint64_t seed) {
  std::vector<ChemotaxisStart> starts;
  for (const auto& s : explicit_starts) {
    if (s.size() != 3) throw Error("--start: expected X,Y,HEADING (px, px, degrees)");
    starts.push_back({s[0], s[1], s[2] * std::numbers::pi / 180.0});
  }
  if (!starts.empty()) return starts;
  if (random_count > 0) {
    Rng rng(stream_seed(seed, 0, 0));
    for (int k = 0; k < random_count; ++k) starts.push_back(task.random_start(rng));
    return starts;
  }
  return task.starts();
}

Rng playback_rng(std::uint64_t seed, std::size_t trial) { return Rng(stream_seed(seed, 1, trial)); }

}  // namespace evodyn
