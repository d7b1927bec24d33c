#pragma once
// Decoded parameters of a random genome: every parameter uniform in its kind's default range (a
// body feature in its own).
// Shared by the tests and the benchmarks, so both score the same kind of genomes.
#include <cstdint>
#include <vector>

#include "evodyn/base/rng.hpp"
#include "evodyn/genome/encoding.hpp"

namespace evodyn::testing {

inline std::vector<double> random_params(const std::vector<ParamSpec>& specs, std::uint64_t seed) {
  const KindRanges ranges;
  Rng rng(seed);
  std::vector<double> params;
  for (const auto& spec : specs) {
    const Interval& range = ranges.of(spec);
    params.push_back(rng.uniform(range.lo, range.hi));
  }
  return params;
}

}  // namespace evodyn::testing
