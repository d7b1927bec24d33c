#include "evodyn/eval/rescore.hpp"

#include <algorithm>
#include <cmath>

#include "evodyn/base/rng.hpp"

namespace evodyn {

Rescore rescore(Evaluator& evaluator, const std::vector<double>& params, std::uint64_t seed, std::int64_t draws) {
  // Bounded batches keep memory flat for large draw counts; the sum runs in draw
  // order, so the result does not depend on how the batches were split.
  constexpr std::int64_t kBatch = 512;
  std::vector<double> errors;
  errors.reserve(static_cast<std::size_t>(draws));
  Rescore r;
  for (std::int64_t first = 0; first < draws; first += kBatch) {
    const std::int64_t n = std::min(kBatch, draws - first);
    const std::vector<std::vector<double>> batch(static_cast<std::size_t>(n), params);
    std::vector<std::uint64_t> seeds(static_cast<std::size_t>(n));
    for (std::int64_t k = 0; k < n; ++k) seeds[k] = draw_seed(seed, static_cast<std::uint64_t>(first + k));
    const BatchResult result = evaluator.evaluate(batch, seeds);
    errors.insert(errors.end(), result.errors.begin(), result.errors.end());
    r.diverged += static_cast<std::int64_t>(result.diverged);
  }
  double sum = 0.0;
  for (double e : errors) sum += e;
  r.mean = sum / static_cast<double>(draws);
  double squares = 0.0;
  for (double e : errors) squares += (e - r.mean) * (e - r.mean);
  r.std = draws > 1 ? std::sqrt(squares / static_cast<double>(draws - 1)) : 0.0;
  return r;
}

}  // namespace evodyn
