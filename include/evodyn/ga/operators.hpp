#pragma once
// The variation operators: two-point crossover and per-bit mutation.
#include <cstddef>
#include <cstdint>
#include <span>

#include "evodyn/genome/encoding.hpp"
#include "evodyn/base/rng.hpp"

namespace evodyn::ga {

// Swaps the loci [first, second) of a and b, with two cut points drawn
// uniformly from 0..n (distinct, ordered). Returns true if either genome changed.
bool two_point_crossover(std::span<std::uint8_t> a, std::span<std::uint8_t> b, Rng& rng);

// Flips each locus of every genome independently with probability `rate`. The
// flips are placed by geometric gaps over the concatenated loci (the same
// distribution as one Bernoulli draw per bit, and far fewer draws at the tiny
// rates the paper uses). changed[g] is set to 1 for each genome that was hit.
// Returns the number of flips.
std::int64_t mutate(std::span<Bits> genomes, double rate, Rng& rng, std::span<std::uint8_t> changed);

// Fills a genome with independent fair bits.
void randomize(std::span<std::uint8_t> bits, Rng& rng);

}  // namespace evodyn::ga
