#pragma once
// A played chemotaxis trial, step by step: what the analyses, replays and figures read.
#include <cstdint>
#include <vector>

#include "evodyn/tasks/chemotaxis/task.hpp"

namespace evodyn {

// Everything recorded at each step of a played trial.
struct ChemotaxisTrace {
  double dt = 0.1;
  std::vector<double> time, x, y, heading, turn_rate, distance;
  std::vector<std::vector<double>> intensity;  // [step][sensor]
  std::vector<std::vector<double>> state, output;  // [step][neuron]
};

// Plays one trial (neuron states from rng) for `steps` steps and traces it.
ChemotaxisTrace trace_chemotaxis_trial(ChemotaxisEpisode& episode, const ChemotaxisStart& start, Rng& rng, int steps);

// Starts for playing a genome back: explicit ones ([x, y, heading_degrees] each), else
// `random_count` uniform starts drawn from `seed`, else the task's own.
std::vector<ChemotaxisStart> play_starts(const ChemotaxisModel& model,
                                             const std::vector<std::vector<double>>& explicit_starts,
                                             int random_count, std::uint64_t seed);
// The neuron-state stream of played trial k (independent of how many trials there are).
Rng play_rng(std::uint64_t seed, std::size_t trial);

}  // namespace evodyn
