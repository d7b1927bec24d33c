#pragma once
// `evodyn analyze behavior`: a chemotaxis genome played from the task's starts or fresh random
// ones, each trial classified (chemotaxis_behavior.hpp), and the whole as the JSON it prints.
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "evodyn/analysis/chemotaxis_behavior.hpp"
#include "evodyn/io/genome_file.hpp"

namespace evodyn {

struct BehaviorRequest {
  int random_starts = 0;                              // > 0: this many random starts instead of the task's own
  std::uint64_t seed = 1;                             // of the random starts and neuron states
  std::vector<std::vector<double>> explicit_starts;   // x, y (px), heading (degrees) each
  std::function<void(Config&)> overrides;             // applied to the genome's config (the CLI's --set, --model)
  std::vector<std::pair<std::string, double>> criteria;  // by name (behavior_criterion_names), in order
};

struct BehaviorReport {
  std::vector<TrialBehavior> trials;
  BehaviorCriteria criteria;
  // {"trials": [...], "within_radius", "criteria", "success_fraction", "remains_fraction",
  //  "mean_squared_distance", "near_patch_classes", "far_approach_classes", "klinotaxis_to_tropotaxis"}
  nlohmann::json json;
};

// Throws Error naming `source` when the genome is not a chemotaxis genome.
BehaviorReport analyze_behavior(GenomeRecord genome, const std::string& source, const BehaviorRequest& request);

}  // namespace evodyn
