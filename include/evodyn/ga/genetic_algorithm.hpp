#pragma once
// A generational genetic algorithm with GAucsd 1.4 semantics (it minimizes):
// sigma scaling against the current generation, Baker's stochastic universal
// sampling, a shuffled mating pool crossed in adjacent pairs at two points,
// independent per-bit mutation, elitism, convergence statistics with early stops,
// the best distinct structures ever seen, and Dynamic Parameter Encoding.
// It knows bit strings, the encoding's intervals and errors, nothing of tasks.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "evodyn/genome/encoding.hpp"
#include "evodyn/base/rng.hpp"

namespace evodyn {

enum class SearchMode { Standard, RandomSampling, SelectionOnly, CrossoverOnly, MutationOnly };

// The places where GAucsd's behaviour is one choice among others; the first of each is GAucsd's.
enum class DpeCounting { Integer, Real };   // how DPE's smoothed counts meet the threshold
enum class EliteSlot { Last, Random };      // which member the lost previous best replaces
enum class StopCheck { Report, Generation };  // when the budget and the stopping rules are checked

// The Appendix's chemotaxis settings are the defaults (the config schema takes its defaults
// from here).
struct GaSettings {
  std::int64_t population_size = 500;
  std::int64_t total_trials = 48000;
  double crossover_rate = 0.6;
  double mutation_rate = 0.0002;
  double generation_gap = 1.0;
  double sigma_scaling = 2.0;
  std::int64_t structures_saved = 49;
  std::int64_t max_gens_without_eval = 2;
  bool convergence_stats = true;  // option c
  bool elitism = true;            // option e
  bool log = true;                // option l
  bool evaluate_all = true;       // option a
  double maximum_bias = 0.99;
  std::int64_t max_convergence = 0;
  double convergence_threshold = 0.9;
  bool dpe = true;
  double dpe_time_constant = 25.0;
  SearchMode mode = SearchMode::Standard;
  DpeCounting dpe_counts = DpeCounting::Integer;
  EliteSlot elite_slot = EliteSlot::Last;
  StopCheck stop_check = StopCheck::Report;
  std::int64_t report_interval = 0;  // trials; 0: GAucsd's setup default for total_trials
};

struct GenerationStats {
  std::int64_t generation = 0;
  std::int64_t trials = 0;        // evaluations so far, this generation included
  std::int64_t evaluated = 0;     // evaluations made in this generation
  double best = 0.0;              // best error of this generation
  double mean = 0.0;
  double std = 0.0;               // sample standard deviation (n - 1)
  double best_ever = 0.0;
  double bias = 0.0;              // mean majority-allele fraction over loci
  std::int64_t converged = 0;     // loci whose majority fraction >= convergence threshold
  std::int64_t dpe_zooms = 0;     // zooms so far
  std::int64_t diverged = 0;      // genomes of this generation whose simulation diverged
};

struct DpeZoom {
  std::int64_t generation = 0;
  std::size_t parameter = 0;
  std::string name;
  char half = 'L';  // 'L'ower, 'M'iddle or 'U'pper half
  Interval before, after;
};

struct SavedStructure {
  Bits bits;
  std::vector<double> parameters;  // decoded with the intervals in force when it was scored
  std::vector<Interval> intervals;
  double error = 0.0;
  std::int64_t generation = 0;
};

class GeneticAlgorithm {
 public:
  GeneticAlgorithm(GaSettings settings, Encoding encoding, std::uint64_t seed);

  const GaSettings& settings() const { return settings_; }
  const Encoding& encoding() const { return encoding_; }
  std::int64_t generation() const { return generation_; }
  std::int64_t trials() const { return trials_; }
  const std::vector<Bits>& population() const { return population_; }

  // Before generation 0 is recorded: replaces the random population by `genome` and copies of it
  // with each bit flipped at `flip_rate` (drawn from the GA's stream), decoded on `intervals`
  // (a saved genome's DPE intervals, so it keeps its values). DPE's counts start afresh.
  void start_around(const Bits& genome, const std::vector<Interval>& intervals, double flip_rate);

  // Indices of the current population to evaluate (every one under option 'a').
  std::vector<std::size_t> needs_evaluation() const;
  // Errors of those genomes, in the same order; updates statistics, best and saved structures.
  void record(std::span<const std::size_t> indices, std::span<const double> errors, std::int64_t diverged);
  const GenerationStats& stats() const { return stats_; }
  // The current population's errors, index for index (a genome not evaluated this generation
  // keeps the error it was copied with).
  std::span<const double> errors() const { return errors_; }

  // True when the budget is spent or a stopping rule fired at a check (every generation, or
  // GAucsd's reports); reason says which.
  bool finished() const;
  std::string stop_reason() const;

  // Selection, crossover, mutation and elitism make the next generation; then DPE
  // counts its bits and zooms (as GAucsd does on its new population). Returns the
  // zooms it made, stamped with the new generation's number.
  std::vector<DpeZoom> advance();

  const SavedStructure& best_ever() const;
  const std::vector<SavedStructure>& saved_structures() const { return saved_; }

  // Everything needed to continue bit-identically (population, errors, RNG, DPE
  // state, intervals, saved structures, counters).
  nlohmann::json save_state() const;
  void restore_state(const nlohmann::json& state);

 private:
  GaSettings settings_;
  Encoding encoding_;
  Rng rng_;
  std::int64_t generation_ = 0;
  std::int64_t trials_ = 0;
  std::int64_t gens_without_eval_ = 0;
  std::vector<Bits> population_;
  std::vector<double> errors_;
  std::vector<std::uint8_t> evaluated_;
  std::vector<double> dpe_top_one_, dpe_top_zero_, dpe_second_zero_;  // smoothed counts per parameter
  std::vector<SavedStructure> saved_;
  std::vector<SavedStructure> best_;  // saved_ with room for one, kept even when structures_saved = 0
  std::int64_t dpe_zoom_count_ = 0;
  GenerationStats stats_;

  double effective_crossover_rate() const;
  double effective_mutation_rate() const;
  void breed_next_generation();
  void apply_elitism();
  std::vector<DpeZoom> dynamic_parameter_encoding();

  // Scratch reused every generation so that breeding allocates nothing.
  std::vector<Bits> next_;
  std::vector<double> next_errors_, expected_;
  std::vector<std::uint8_t> next_evaluated_, mutated_;
  std::vector<std::size_t> pool_, survivors_;
  std::vector<std::uint32_t> ones_;
};

}  // namespace evodyn
