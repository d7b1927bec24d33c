// GaSettings from the ga.* keys of src/config/core_schema.cpp (the schema has
// already checked types and bounds; here only what it cannot express).
#include <initializer_list>
#include <utility>

#include "evodyn/error.hpp"
#include "evodyn/ga.hpp"

namespace evodyn {
namespace {

// The enumerator a string key names (the schema already limits it to these names).
template <typename E>
E choice(const Config& config, const std::string& key, std::initializer_list<std::pair<const char*, E>> names) {
  const std::string& value = config.get_string(key);
  for (const auto& [name, e] : names)
    if (value == name) return e;
  throw Error(config.source() + ": " + key + ": unknown value '" + value + "'");
}

}  // namespace

GaSettings GaSettings::from_config(const Config& config) {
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
  s.mode = choice<SearchMode>(config, "ga.mode",
                              {{"standard", SearchMode::Standard}, {"random", SearchMode::RandomSampling},
                               {"selection", SearchMode::SelectionOnly}, {"crossover", SearchMode::CrossoverOnly},
                               {"mutation", SearchMode::MutationOnly}});
  s.dpe_counts = choice<DpeCounting>(config, "ga.dpe_counts",
                                     {{"integer", DpeCounting::Integer}, {"real", DpeCounting::Real}});
  s.elite_slot = choice<EliteSlot>(config, "ga.elite_slot", {{"last", EliteSlot::Last}, {"random", EliteSlot::Random}});
  s.stop_check = choice<StopCheck>(config, "ga.stop_check",
                                   {{"report", StopCheck::Report}, {"generation", StopCheck::Generation}});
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
