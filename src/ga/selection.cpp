#include "evodyn/ga/selection.hpp"

#include <algorithm>
#include <cmath>

namespace evodyn::ga {

void sigma_scaled_expectations(std::span<const double> errors, double sigma_factor,
                               std::span<double> expected) {
  const std::size_t n = errors.size();
  double mean = 0.0;
  for (double f : errors) mean += f;
  mean /= static_cast<double>(n);
  double squares = 0.0;
  for (double f : errors) squares += (f - mean) * (f - mean);
  const double std = n > 1 ? std::sqrt(squares / static_cast<double>(n - 1)) : 0.0;
  const double baseline = mean + sigma_factor * std;

  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    expected[i] = std::max(baseline - errors[i], 0.0);
    total += expected[i];
  }
  if (!(total > 0.0)) {
    std::fill(expected.begin(), expected.end(), 1.0);
    return;
  }
  const double scale = static_cast<double>(n) / total;
  for (double& e : expected) e *= scale;
}

void stochastic_universal_sampling(std::span<const double> expected, Rng& rng,
                                   std::span<std::size_t> pool) {
  const std::size_t n = pool.size();
  const double spin = rng.uniform();
  // Pointers sit at spin + k. Counting the pointers below each cumulative sum,
  // rather than stepping them, keeps the pool exactly n long even when rounding
  // leaves the total a hair under n.
  auto pointers_below = [&](double cumulative) {
    const double count = std::ceil(cumulative - spin);
    return count <= 0.0 ? std::size_t{0} : std::min(n, static_cast<std::size_t>(count));
  };
  std::size_t filled = 0;
  double cumulative = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    cumulative += expected[i];
    const std::size_t upto = i + 1 == expected.size() ? n : pointers_below(cumulative);
    while (filled < upto) pool[filled++] = i;
  }
}

void shuffle(std::span<std::size_t> items, Rng& rng) {
  for (std::size_t i = items.size(); i > 1; --i) {
    const std::size_t j = rng.below(i);
    std::swap(items[i - 1], items[j]);
  }
}

}  // namespace evodyn::ga
