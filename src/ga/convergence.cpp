#include "evodyn/ga/convergence.hpp"

#include <algorithm>

namespace evodyn::ga {

Convergence convergence(std::span<const Bits> population, double threshold,
                        std::vector<std::uint32_t>& ones_scratch) {
  Convergence result;
  if (population.empty()) return result;
  const std::size_t length = population.front().size();
  ones_scratch.assign(length, 0);
  for (const Bits& genome : population) {
    const std::uint8_t* bit = genome.data();
    std::uint32_t* ones = ones_scratch.data();
    for (std::size_t k = 0; k < length; ++k) ones[k] += bit[k];
  }
  const double n = static_cast<double>(population.size());
  double sum = 0.0;
  for (std::uint32_t ones : ones_scratch) {
    const double majority = std::max(ones, static_cast<std::uint32_t>(population.size()) - ones) / n;
    sum += majority;
    if (majority >= threshold) ++result.converged;
  }
  result.bias = length == 0 ? 0.0 : sum / static_cast<double>(length);
  return result;
}

}  // namespace evodyn::ga
