// The generation cycle: record errors, check the stopping rules, breed the next
// generation, then let DPE zoom. Save and restore live in ga_state.cpp.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "evodyn/base/error.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"
#include "evodyn/ga/convergence.hpp"
#include "evodyn/ga/dpe.hpp"
#include "evodyn/ga/operators.hpp"
#include "evodyn/ga/reports.hpp"
#include "evodyn/ga/saved_structures.hpp"
#include "evodyn/ga/selection.hpp"

namespace evodyn {
namespace {

std::size_t rounded(double x) { return static_cast<std::size_t>(std::llround(x)); }

ga::DpeCounts unbiased_counts(std::int64_t population_size) {
  const double half = 0.5 * static_cast<double>(population_size);
  return {half, half, half};
}

}  // namespace

GeneticAlgorithm::GeneticAlgorithm(GaSettings settings, Encoding encoding, std::uint64_t seed)
    : settings_(settings), encoding_(std::move(encoding)), rng_(seed) {
  if (settings_.population_size < 2)
    throw Error("ga.population_size: must be at least 2, got " + std::to_string(settings_.population_size));
  if (encoding_.bit_count() == 0) throw Error("GA: the task has no parameters to evolve");
  if (settings_.dpe && !(settings_.dpe_time_constant >= 1.0))
    throw Error("ga.dpe_time_constant: must be >= 1 generation");
  if (settings_.report_interval == 0) settings_.report_interval = ga::default_report_interval(settings_.total_trials);
  const auto n = static_cast<std::size_t>(settings_.population_size);
  population_.assign(n, Bits(encoding_.bit_count()));
  for (Bits& genome : population_) ga::randomize(genome, rng_);
  errors_.assign(n, 0.0);
  evaluated_.assign(n, 0);
  const ga::DpeCounts start = unbiased_counts(settings_.population_size);
  dpe_top_one_.assign(encoding_.param_count(), start.top_one);
  dpe_top_zero_.assign(encoding_.param_count(), start.top_zero);
  dpe_second_zero_.assign(encoding_.param_count(), start.second_zero);

  next_ = population_;
  next_errors_.assign(n, 0.0);
  expected_.assign(n, 0.0);
  next_evaluated_.assign(n, 0);
  mutated_.assign(n, 0);
  pool_.assign(n, 0);
  survivors_.assign(n, 0);
}

void GeneticAlgorithm::start_around(const Bits& genome, const std::vector<Interval>& intervals, double flip_rate) {
  if (trials_ > 0 || generation_ > 0) throw Error("GA: a population can only be started around a genome before generation 0");
  if (genome.size() != encoding_.bit_count())
    throw Error("GA: the start genome has " + std::to_string(genome.size()) + " bits, the encoding " +
                std::to_string(encoding_.bit_count()));
  if (intervals.size() != encoding_.param_count())
    throw Error("GA: the start genome has " + std::to_string(intervals.size()) + " intervals, the encoding " +
                std::to_string(encoding_.param_count()) + " parameters");
  if (!(flip_rate >= 0.0 && flip_rate <= 1.0)) throw Error("GA: the start flip rate must be in [0, 1]");
  encoding_.intervals() = intervals;
  std::fill(population_.begin(), population_.end(), genome);
  std::fill(mutated_.begin(), mutated_.end(), 0);
  ga::mutate(std::span(population_).subspan(1), flip_rate, rng_, mutated_);
}

double GeneticAlgorithm::effective_crossover_rate() const {
  const bool off = settings_.mode == SearchMode::SelectionOnly || settings_.mode == SearchMode::MutationOnly;
  return off ? 0.0 : settings_.crossover_rate;
}

double GeneticAlgorithm::effective_mutation_rate() const {
  const bool off = settings_.mode == SearchMode::SelectionOnly || settings_.mode == SearchMode::CrossoverOnly;
  return off ? 0.0 : settings_.mutation_rate;
}

std::vector<std::size_t> GeneticAlgorithm::needs_evaluation() const {
  std::vector<std::size_t> indices;
  indices.reserve(population_.size());
  for (std::size_t i = 0; i < population_.size(); ++i)
    if (settings_.evaluate_all || !evaluated_[i]) indices.push_back(i);
  return indices;
}

void GeneticAlgorithm::record(std::span<const std::size_t> indices, std::span<const double> errors,
                              std::int64_t diverged) {
  if (indices.size() != errors.size())
    throw Error("GA: record() got " + std::to_string(indices.size()) + " indices but " +
                std::to_string(errors.size()) + " errors");
  const auto saved_capacity = static_cast<std::size_t>(settings_.structures_saved);
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const std::size_t i = indices[k];
    if (i >= population_.size())
      throw Error("GA: record() got index " + std::to_string(i) + " beyond the population");
    if (!std::isfinite(errors[k]))
      throw Error("GA: genome " + std::to_string(i) + " of generation " + std::to_string(generation_) +
                  " got a non-finite error");
    errors_[i] = errors[k];
    evaluated_[i] = 1;
    ga::offer_structure(saved_, saved_capacity, population_[i], encoding_, errors[k], generation_);
    ga::offer_structure(best_, 1, population_[i], encoding_, errors[k], generation_);
  }
  for (std::size_t i = 0; i < population_.size(); ++i)
    if (!evaluated_[i])
      throw Error("GA: genome " + std::to_string(i) + " of generation " + std::to_string(generation_) +
                  " was changed but not evaluated");

  trials_ += static_cast<std::int64_t>(indices.size());
  gens_without_eval_ = indices.empty() ? gens_without_eval_ + 1 : 0;

  const double n = static_cast<double>(errors_.size());
  double mean = 0.0;
  for (double e : errors_) mean += e;
  mean /= n;
  double squares = 0.0;
  for (double e : errors_) squares += (e - mean) * (e - mean);
  const ga::Convergence convergence =
      ga::convergence(population_, settings_.convergence_threshold, ones_);

  stats_.generation = generation_;
  stats_.trials = trials_;
  stats_.evaluated = static_cast<std::int64_t>(indices.size());
  stats_.best = *std::min_element(errors_.begin(), errors_.end());
  stats_.mean = mean;
  stats_.std = std::sqrt(squares / (n - 1.0));
  stats_.best_ever = best_.front().error;
  stats_.bias = convergence.bias;
  stats_.converged = convergence.converged;
  stats_.dpe_zooms = dpe_zoom_count_;
  stats_.diverged = diverged;
}

std::string GeneticAlgorithm::stop_reason() const {
  // Under GAucsd's reports (with option c, as in GAucsd) the budget and the convergence rules
  // wait for a report, and the budget is held against the report's trial count.
  std::optional<std::int64_t> counted = trials_;
  if (settings_.stop_check == StopCheck::Report && settings_.convergence_stats)
    counted = ga::report_reached(trials_ - stats_.evaluated, trials_, settings_.report_interval);
  if (counted) {
    if (*counted >= settings_.total_trials)
      return "trial budget spent (" + std::to_string(trials_) + " trials)";
    if (settings_.convergence_stats && stats_.trials > 0 && stats_.bias >= settings_.maximum_bias)
      return "population converged (bias " + std::to_string(stats_.bias) + ")";
    if (settings_.convergence_stats && settings_.max_convergence > 0 &&
        stats_.converged >= settings_.max_convergence)
      return std::to_string(stats_.converged) + " bits converged";
  }
  // A generation that evaluates nothing adds no trials, so this rule cannot wait for a report.
  if (settings_.max_gens_without_eval > 0 && gens_without_eval_ >= settings_.max_gens_without_eval)
    return std::to_string(gens_without_eval_) + " generations without a new evaluation";
  return {};
}

bool GeneticAlgorithm::finished() const { return !stop_reason().empty(); }

const SavedStructure& GeneticAlgorithm::best_ever() const {
  if (best_.empty()) throw Error("GA: no genome has been evaluated yet");
  return best_.front();
}

std::vector<DpeZoom> GeneticAlgorithm::advance() {
  if (settings_.mode == SearchMode::RandomSampling) {
    for (Bits& genome : population_) ga::randomize(genome, rng_);
    std::fill(evaluated_.begin(), evaluated_.end(), 0);
  } else {
    breed_next_generation();
  }
  ++generation_;
  return settings_.dpe ? dynamic_parameter_encoding() : std::vector<DpeZoom>{};
}

void GeneticAlgorithm::breed_next_generation() {
  const std::size_t n = population_.size();
  ga::sigma_scaled_expectations(errors_, settings_.sigma_scaling, expected_);
  ga::stochastic_universal_sampling(expected_, rng_, pool_);
  ga::shuffle(pool_, rng_);

  // Generation gap: the first `offspring` slots hold the new structures; the
  // others carry over old members chosen uniformly without replacement, unchanged.
  const std::size_t offspring = std::min(n, rounded(settings_.generation_gap * static_cast<double>(n)));
  if (offspring < n) {
    std::iota(survivors_.begin(), survivors_.end(), std::size_t{0});
    ga::shuffle(survivors_, rng_);
    std::copy(survivors_.begin() + static_cast<std::ptrdiff_t>(offspring), survivors_.end(),
              pool_.begin() + static_cast<std::ptrdiff_t>(offspring));
  }
  for (std::size_t i = 0; i < n; ++i) {
    next_[i] = population_[pool_[i]];  // same length: copies, never allocates
    next_errors_[i] = errors_[pool_[i]];
    next_evaluated_[i] = evaluated_[pool_[i]];
  }

  const std::size_t crossed = std::min(offspring, rounded(effective_crossover_rate() * static_cast<double>(n)));
  for (std::size_t i = 0; i + 1 < crossed; i += 2)
    if (ga::two_point_crossover(next_[i], next_[i + 1], rng_)) next_evaluated_[i] = next_evaluated_[i + 1] = 0;

  std::fill(mutated_.begin(), mutated_.end(), 0);
  ga::mutate(std::span(next_).first(offspring), effective_mutation_rate(), rng_, mutated_);
  for (std::size_t i = 0; i < offspring; ++i)
    if (mutated_[i]) next_evaluated_[i] = 0;

  if (settings_.elitism) apply_elitism();
  population_.swap(next_);
  errors_.swap(next_errors_);
  evaluated_.swap(next_evaluated_);
}

void GeneticAlgorithm::apply_elitism() {
  const auto best = static_cast<std::size_t>(std::min_element(errors_.begin(), errors_.end()) - errors_.begin());
  const Bits& elite = population_[best];
  if (std::find(next_.begin(), next_.end(), elite) != next_.end()) return;
  // GAucsd's elitist.c takes the last member; the mating pool is shuffled, so either way
  // the elite replaces an arbitrary offspring.
  const std::size_t slot = settings_.elite_slot == EliteSlot::Last ? next_.size() - 1 : rng_.below(next_.size());
  next_[slot] = elite;
  next_errors_[slot] = errors_[best];
  next_evaluated_[slot] = evaluated_[best];
}

std::vector<DpeZoom> GeneticAlgorithm::dynamic_parameter_encoding() {
  std::vector<DpeZoom> zooms;
  const int bits = encoding_.bits_per_param();
  const double few = (1.0 - settings_.convergence_threshold) * static_cast<double>(settings_.population_size);
  for (std::size_t p = 0; p < encoding_.param_count(); ++p) {
    ga::DpeCounts smoothed{dpe_top_one_[p], dpe_top_zero_[p], dpe_second_zero_[p]};
    ga::smooth_dpe_counts(smoothed, ga::count_dpe_bits(population_, p, bits), settings_.dpe_time_constant);
    const char half = settings_.dpe_counts == DpeCounting::Real
                          ? ga::dpe_decision(smoothed, few)
                          : ga::dpe_decision(ga::truncated_dpe_counts(smoothed, settings_.population_size), std::trunc(few));
    if (half != 0) {
      Interval& interval = encoding_.intervals()[p];
      const Interval before = interval;
      interval = ga::zoom_interval(before, half);
      for (Bits& genome : population_) ga::zoom_genome(genome, p, bits, half, rng_);
      std::fill(evaluated_.begin(), evaluated_.end(), 0);
      smoothed = unbiased_counts(settings_.population_size);
      ++dpe_zoom_count_;
      zooms.push_back({generation_, p, encoding_.params()[p].name, half, before, interval});
    }
    dpe_top_one_[p] = smoothed.top_one;
    dpe_top_zero_[p] = smoothed.top_zero;
    dpe_second_zero_[p] = smoothed.second_zero;
  }
  return zooms;
}

}  // namespace evodyn
