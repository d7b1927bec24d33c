#pragma once
// `evodyn replay`: each task registers how it plays a saved genome back and what it
// writes (per-step CSV traces, summary.json, figures) into the output folder.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "evodyn/genome_file.hpp"

namespace evodyn {

struct ReplayOptions {
  std::filesystem::path out;               // created if missing
  int random_starts = 0;                   // > 0: this many random starts instead of the task's own
  std::uint64_t seed = 1;                  // seed of the random starts and neuron states
  std::vector<std::vector<double>> starts; // explicit starts; their meaning is the task's (x, y, heading for chemotaxis)
  double duration = 0.0;                   // 0: the task's run length
  bool lesion_sensors = false;             // remove sensory input (walker lesion studies)
};

using ReplayFunction = std::function<void(const GenomeRecord& genome, const ReplayOptions& options)>;

struct ReplayRegistrar {
  ReplayRegistrar(std::string task_name, ReplayFunction replay);
};
const ReplayFunction& find_replay(const std::string& task_name);  // throws Error if the task has none

}  // namespace evodyn
