// GaSettings from the ga.* keys of src/experiment/core_schema.cpp (the schema has
// already checked types and bounds; here only what it cannot express).
#include "choices.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/experiment/experiment.hpp"

namespace evodyn {

GaSettings ga_settings(const Config& config) {
  GaSettings s;
  s.population_size = config.get_int("ga.population_size");
  s.total_trials = config.get_int("ga.total_trials");
  s.crossover_rate = config.get_double("ga.crossover_rate");
  s.mutation_rate = config.get_double("ga.mutation_rate");
  s.generation_gap = config.get_double("ga.generation_gap");
  s.sigma_scaling = config.get_double("ga.sigma_scaling");
  s.structures_saved = config.get_int("ga.structures_saved");
  s.max_gens_without_eval = config.get_int("ga.max_gens_without_eval");
  s.maximum_bias = config.get_double("ga.maximum_bias");
  s.max_convergence = config.get_int("ga.max_convergence");
  s.convergence_threshold = config.get_double("ga.convergence_threshold");
  s.dpe = config.get_bool("ga.dpe");
  s.dpe_time_constant = config.get_double("ga.dpe_time_constant");
  s.mode = choices::value_of(choices::kSearchModes, config, "ga.mode");
  s.dpe_counts = choices::value_of(choices::kDpeCounts, config, "ga.dpe_counts");
  s.elite_slot = choices::value_of(choices::kEliteSlots, config, "ga.elite_slot");
  s.stop_check = choices::value_of(choices::kStopChecks, config, "ga.stop_check");
  s.report_interval = config.get_int("ga.report_interval");

  s.convergence_stats = s.elitism = s.log = s.evaluate_all = false;
  for (char letter : config.get_string("ga.options")) {
    switch (letter) {
      case 'c': s.convergence_stats = true; break;
      case 'e': s.elitism = true; break;
      case 'l': s.log = true; break;
      case 'a': s.evaluate_all = true; break;
      default:
        throw Error(config.source() + ": ga.options: unknown letter '" + std::string(1, letter) +
                    "' (known: c, e, l, a)");
    }
  }
  return s;
}

}  // namespace evodyn
