#pragma once
// GAucsd's convergence statistics over a population of bit strings.
#include <cstdint>
#include <span>
#include <vector>

#include "evodyn/genome/encoding.hpp"

namespace evodyn::ga {

struct Convergence {
  double bias = 0.0;            // mean over loci of the majority allele's fraction
  std::int64_t converged = 0;   // loci whose majority fraction >= threshold
};

// ones_scratch is resized to the genome length and reused, so a caller that
// keeps it allocates nothing per generation.
Convergence convergence(std::span<const Bits> population, double threshold,
                        std::vector<std::uint32_t>& ones_scratch);

}  // namespace evodyn::ga
