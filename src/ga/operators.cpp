#include "evodyn/ga/operators.hpp"

#include <algorithm>
#include <cmath>

namespace evodyn::ga {

bool two_point_crossover(std::span<std::uint8_t> a, std::span<std::uint8_t> b, Rng& rng) {
  const std::size_t n = a.size();
  if (n < 2) return false;
  // Two distinct cut points among the n + 1 gaps (both ends included), so every
  // segment, a prefix and a suffix among them, is equally likely to be swapped.
  std::size_t first = rng.below(n + 1);
  std::size_t second = rng.below(n);
  if (second >= first) ++second;
  if (first > second) std::swap(first, second);
  bool changed = false;
  for (std::size_t k = first; k < second; ++k) {
    changed |= a[k] != b[k];
    std::swap(a[k], b[k]);
  }
  return changed;
}

std::int64_t mutate(std::span<Bits> genomes, double rate, Rng& rng, std::span<std::uint8_t> changed) {
  if (rate <= 0.0 || genomes.empty()) return 0;
  const std::size_t length = genomes.front().size();
  const std::size_t total = length * genomes.size();
  if (length == 0) return 0;
  std::int64_t flips = 0;
  auto flip = [&](std::size_t locus) {
    const std::size_t g = locus / length;
    genomes[g][locus % length] ^= 1u;
    changed[g] = 1;
    ++flips;
  };
  if (rate >= 1.0) {
    for (std::size_t locus = 0; locus < total; ++locus) flip(locus);
    return flips;
  }
  // Gap to the next flip ~ Geometric(rate): floor(log(u) / log(1 - rate)), u in (0, 1].
  const double log_keep = std::log1p(-rate);
  auto gap = [&] {
    const double u = 1.0 - rng.uniform();
    const double skip = std::floor(std::log(u) / log_keep);
    return skip >= static_cast<double>(total) ? total : static_cast<std::size_t>(skip);
  };
  for (std::size_t locus = gap(); locus < total; locus += 1 + gap()) flip(locus);
  return flips;
}

void randomize(std::span<std::uint8_t> bits, Rng& rng) {
  std::uint64_t word = 0;
  for (std::size_t k = 0; k < bits.size(); ++k) {
    if (k % 64 == 0) word = rng.next();
    bits[k] = static_cast<std::uint8_t>(word & 1u);
    word >>= 1;
  }
}

}  // namespace evodyn::ga
