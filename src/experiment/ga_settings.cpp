// GaSettings from the ga.* keys of src/experiment/core_schema.cpp (the schema has
// already checked types and bounds; here only what it cannot express).
#include "evodyn/base/error.hpp"
#include "evodyn/experiment/experiment.hpp"

namespace evodyn {
namespace {

// ga.mode's words for the search modes of the paper's section 4.
constexpr std::pair<const char*, SearchMode> kModes[] = {{"standard", SearchMode::Standard},
                                                         {"random", SearchMode::RandomSampling},
                                                         {"selection", SearchMode::SelectionOnly},
                                                         {"crossover", SearchMode::CrossoverOnly},
                                                         {"mutation", SearchMode::MutationOnly}};

SearchMode mode_from(const Config& config) {
  const std::string& mode = config.get_string("ga.mode");
  for (const auto& [name, value] : kModes)
    if (mode == name) return value;
  throw Error(config.source() + ": ga.mode: unknown mode '" + mode + "'");
}

}  // namespace

const char* search_mode_name(SearchMode mode) {
  for (const auto& [name, value] : kModes)
    if (mode == value) return name;
  return "standard";
}

std::vector<std::string> search_mode_names() {
  std::vector<std::string> names;
  for (const auto& entry : kModes) names.emplace_back(entry.first);
  return names;
}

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
  s.mode = mode_from(config);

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
