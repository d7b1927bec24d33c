#pragma once
// Re-scoring: a genome's error over many fresh noisy draws (neuron states, starts), because
// the best single draw of a noisy search flatters itself.
#include <cstdint>
#include <vector>

#include "evodyn/eval/evaluator.hpp"

namespace evodyn {

struct Rescore {
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n - 1)
  std::int64_t diverged = 0;
};
// Scores one genome over `draws` fresh noisy draws, draw k seeded by draw_seed(seed, k).
Rescore rescore(Evaluator& evaluator, const std::vector<double>& params, std::uint64_t seed, std::int64_t draws);

}  // namespace evodyn
