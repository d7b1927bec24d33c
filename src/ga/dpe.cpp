#include "evodyn/ga/dpe.hpp"

#include <cmath>

#include "evodyn/base/error.hpp"

namespace evodyn::ga {

DpeCounts count_dpe_bits(std::span<const Bits> population, std::size_t param, int bits_per_param) {
  const std::size_t top = param * static_cast<std::size_t>(bits_per_param);
  std::size_t top_ones = 0, second_zeros = 0;
  for (const Bits& genome : population) {
    top_ones += genome[top];
    second_zeros += 1u - genome[top + 1];
  }
  const double n = static_cast<double>(population.size());
  return {static_cast<double>(top_ones), n - static_cast<double>(top_ones),
          static_cast<double>(second_zeros)};
}

void smooth_dpe_counts(DpeCounts& smoothed, const DpeCounts& count, double tau) {
  const double keep = 1.0 - 1.0 / tau;
  smoothed.top_one = smoothed.top_one * keep + count.top_one / tau;
  smoothed.top_zero = smoothed.top_zero * keep + count.top_zero / tau;
  smoothed.second_zero = smoothed.second_zero * keep + count.second_zero / tau;
}

DpeCounts truncated_dpe_counts(const DpeCounts& smoothed, std::int64_t population_size) {
  const double one = std::trunc(smoothed.top_one);
  return {one, static_cast<double>(population_size) - one + 1.0, std::trunc(smoothed.second_zero)};
}

char dpe_decision(const DpeCounts& smoothed, double few) {
  char half = 0;
  double minority = few;
  if (smoothed.top_one < few) {
    half = 'L';
    minority = smoothed.top_one;
  } else if (smoothed.top_zero < few) {
    half = 'U';
    minority = smoothed.top_zero;
  }
  if (smoothed.second_zero < minority) half = 'M';
  return half;
}

Interval zoom_interval(const Interval& interval, char half) {
  const double width = interval.hi - interval.lo;
  const double mid = interval.lo + 0.5 * width;
  switch (half) {
    case 'L': return {interval.lo, mid};
    case 'U': return {mid, interval.hi};
    case 'M': return {interval.lo + 0.25 * width, interval.hi - 0.25 * width};
  }
  throw Error(std::string("DPE: unknown zoom half '") + half + "'");
}

void zoom_genome(std::span<std::uint8_t> bits, std::size_t param, int bits_per_param, char half,
                 Rng& rng) {
  std::uint8_t* b = bits.data() + param * static_cast<std::size_t>(bits_per_param);
  const int dropped = half == 'M' ? 1 : 0;
  for (int k = dropped; k + 1 < bits_per_param; ++k) b[k] = b[k + 1];
  b[bits_per_param - 1] = rng.bit() ? 1 : 0;
  // In the upper half (or the middle) the old Gray bits below the dropped one
  // are reflected; inverting the first of them undoes the reflection.
  if (half != 'L') b[dropped] ^= 1u;
}

}  // namespace evodyn::ga
