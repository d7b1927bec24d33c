// The keys every experiment has. Names follow GAucsd's parameter file where one
// exists; defaults are the paper's Appendix settings for chemotaxis, and GAucsd's own
// behaviour where evodyn offers another, written once, in GaSettings and Encoding. Keys added
// after runs were first saved carry the value those runs were made under (their legacy value).
#include "choices.hpp"
#include "evodyn/experiment/experiment.hpp"

namespace evodyn {
namespace {

std::string options_of(const GaSettings& ga) {
  std::string letters;
  if (ga.convergence_stats) letters += 'c';
  if (ga.elitism) letters += 'e';
  if (ga.log) letters += 'l';
  if (ga.evaluate_all) letters += 'a';
  return letters;
}

std::vector<double> list_of(const Interval& range) { return {range.lo, range.hi}; }

}  // namespace

Schema core_schema() {
  using T = ValueType;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const GaSettings ga;
  const KindRanges ranges;
  Schema s;
  s.add({"task.name", T::String, std::string(), "Task kind (evodyn info --tasks lists them)"});

  s.add({"ga.total_trials", T::Int, ga.total_trials, "Evaluation budget; the run stops at the first check (ga.stop_check) at or past it", 1, 1e12});
  s.add({"ga.population_size", T::Int, ga.population_size, "Population size", 2, 1e7});
  s.add({"ga.crossover_rate", T::Double, ga.crossover_rate, "Fraction of the mating pool crossed, in adjacent pairs (two-point)", 0, 1});
  s.add({"ga.mutation_rate", T::Double, ga.mutation_rate, "Per-bit flip probability", 0, 1});
  s.add({"ga.generation_gap", T::Double, ga.generation_gap, "Fraction of the population replaced each generation", 0, 1});
  s.add({"ga.scaling_window", T::Int, std::int64_t{-1}, "-1: sigma scaling against the current generation (the only window evodyn implements)", -1, -1});
  s.add({"ga.sigma_scaling", T::Double, ga.sigma_scaling, "Baseline = mean + factor * std; worse than the baseline gets no offspring", 0, inf});
  s.add({"ga.structures_saved", T::Int, ga.structures_saved, "Best distinct genomes ever seen, kept and written out", 0, 1e6});
  s.add({"ga.max_gens_without_eval", T::Int, ga.max_gens_without_eval, "Stop after this many generations that evaluated nothing new (0: never)", 0, 1e9});
  s.add({"ga.options", T::String, options_of(ga), "GAucsd letters: c convergence statistics and stopping rules, e elitism, l log, a evaluate all"});
  s.add({"ga.maximum_bias", T::Double, ga.maximum_bias, "Stop when the mean majority-allele fraction reaches this (needs option c)", 0.5, 1});
  s.add({"ga.max_convergence", T::Int, ga.max_convergence, "Stop when this many bits have converged (0: off)", 0, 1e9});
  s.add({"ga.convergence_threshold", T::Double, ga.convergence_threshold, "A bit has converged when this fraction holds its majority allele", 0.5, 1});
  s.add({"ga.dpe", T::Bool, ga.dpe, "Dynamic Parameter Encoding on or off"});
  s.add({"ga.dpe_time_constant", T::Double, ga.dpe_time_constant, "Smoothing time constant of the DPE bit counts, in generations", 1, inf});
  s.add({"ga.mode", T::String, choices::word(choices::kSearchModes, ga.mode), "Search mode of the paper's section 4",
         -inf, inf, choices::words(choices::kSearchModes)});
  s.add({"ga.dpe_counts", T::String, choices::word(choices::kDpeCounts, ga.dpe_counts),
         "How DPE compares its smoothed bit counts with the threshold: integer (GAucsd: truncated, the "
         "top-zero count taken as N - top-one + 1) or real (the same test for both halves)",
         -inf, inf, choices::words(choices::kDpeCounts), std::nullopt, Value{std::string("real")}});
  s.add({"ga.elite_slot", T::String, choices::word(choices::kEliteSlots, ga.elite_slot),
         "Which member of the new generation the lost previous best replaces (option e): last (GAucsd) or random",
         -inf, inf, choices::words(choices::kEliteSlots), std::nullopt, Value{std::string("random")}});
  s.add({"ga.stop_check", T::String, choices::word(choices::kStopChecks, ga.stop_check),
         "When the budget and the stopping rules are checked: report (GAucsd, with option c: at the first "
         "generation boundary at or past each report, the budget at the first report at or past it) or "
         "generation (every generation boundary)",
         -inf, inf, choices::words(choices::kStopChecks), std::nullopt, Value{std::string("generation")}});
  s.add({"ga.report_interval", T::Int, ga.report_interval,
         "Trials between reports (ga.stop_check = report); 0: GAucsd's setup default for the budget, "
         "(floor(cbrt(total_trials) + 0.5))^2 to two significant digits (1300 for 48000)", 0, 1e12});

  s.add({"encoding.bits_per_parameter", T::Int, std::int64_t{Encoding().bits_per_param()}, "Bits per parameter, Gray-coded", 2, 30});
  s.add({"encoding.grid", T::String, choices::word(choices::kGrids, Encoding().grid()),
         "Values of a parameter's 2^n levels: gaucsd lo + (hi - lo) * level / 2^n (GAucsd; hi is never reached), "
         "inclusive lo + (hi - lo) * level / (2^n - 1) (both ends)",
         -inf, inf, choices::words(choices::kGrids), std::nullopt, Value{std::string("inclusive")}});
  s.add({"encoding.time_constant_range", T::DoubleList, list_of(ranges.time_constant), "Range of time constants [lo, hi]", 1e-6, inf});
  s.add({"encoding.threshold_range", T::DoubleList, list_of(ranges.threshold), "Range of thresholds [lo, hi]"});
  s.add({"encoding.weight_range", T::DoubleList, list_of(ranges.weight), "Range of connection weights [lo, hi]"});
  s.add({"encoding.input_weight_range", T::DoubleList, list_of(ranges.input_weight), "Range of sensor input weights [lo, hi]"});

  s.add({"run.seed", T::Int, std::int64_t{1}, "Run seed: with the config it fixes every random draw", 0, 9.2e18});
  s.add({"run.threads", T::Int, std::int64_t{0}, "Evaluation threads (0: one per core); results do not depend on it", 0, 1024});
  s.add({"run.rescore_draws", T::Int, std::int64_t{100}, "Fresh noisy draws used to re-score the final best genome", 0, 1e7});
  s.add({"run.final_candidates", T::Int, std::int64_t{10}, "The best saved structures re-scored at the end; best.json is the one with the lowest mean (1: the best single draw)", 1, 1e6});
  s.add({"run.selection_draws", T::Int, std::int64_t{30}, "Fresh draws per final candidate when choosing best.json (apart from the reporting draws)", 1, 1e7});
  s.add({"run.from", T::String, std::string(),
         "A saved genome (best.json) to start the population around instead of at random: the genome and "
         "copies with each bit flipped at run.from_flip_rate, on its DPE intervals (evodyn evolve --from)",
         -inf, inf, {}, std::nullopt, std::nullopt, true});
  s.add({"run.from_flip_rate", T::Double, 0.02,
         "Per-bit flip probability of the copies of the run.from genome (its first member is the genome itself)", 0, 1,
         {}, std::nullopt, std::nullopt, true});
  return s;
}

}  // namespace evodyn
