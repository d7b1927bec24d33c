#pragma once
// Selection as GAucsd does it for a minimizing GA: sigma scaling against the
// current generation turns errors into expected offspring counts, and Baker's
// stochastic universal sampling turns those into a mating pool.
#include <cstddef>
#include <span>

#include "evodyn/base/rng.hpp"

namespace evodyn::ga {

// Expected offspring of each error: proportional to F - f with the baseline
// F = mean + sigma_factor * std (sample std, n - 1), zero where f >= F, scaled
// to sum to the population size. When no one beats the baseline (all equal),
// everyone expects exactly one offspring.
void sigma_scaled_expectations(std::span<const double> errors, double sigma_factor,
                               std::span<double> expected);

// Baker's SUS: one spin, expected.size() pointers one unit apart; writes the
// selected indices in population order (so each individual gets the floor or
// the ceiling of its expectation). `expected` must sum to pool.size().
void stochastic_universal_sampling(std::span<const double> expected, Rng& rng,
                                   std::span<std::size_t> pool);

// Fisher-Yates shuffle with evodyn's generator (std::shuffle differs between
// standard libraries).
void shuffle(std::span<std::size_t> items, Rng& rng);

}  // namespace evodyn::ga
