#pragma once
// `evodyn replay`: plays a saved genome back and writes what it did (per-step CSV traces,
// summary.json, figures) into the output folder. Each task with a replay is listed in
// src/replay/replay.cpp.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "evodyn/io/genome_file.hpp"

namespace evodyn {

struct ReplayOptions {
  std::filesystem::path out;               // created if missing
  int random_starts = 0;                   // > 0: this many random starts instead of the task's own
  std::uint64_t seed = 1;                  // seed of the random starts and neuron states
  std::vector<std::vector<double>> starts; // explicit starts; their meaning is the task's (x, y, heading for chemotaxis)
  double duration = 0.0;                   // 0: the task's run length
  bool lesion_sensors = false;             // remove sensory input (walker lesion studies)
  std::function<void(const std::string&)> warn;  // non-fatal problems (figures that could not be drawn)
};

// Throws Error when the genome's task has no replay.
void replay_genome(const GenomeRecord& genome, const ReplayOptions& options);

void replay_chemotaxis(const GenomeRecord& genome, const ReplayOptions& options);
void replay_walker(const GenomeRecord& genome, const ReplayOptions& options);  // "leg" and "walker"
void replay_walker3d(const GenomeRecord& genome, const ReplayOptions& options);

}  // namespace evodyn
