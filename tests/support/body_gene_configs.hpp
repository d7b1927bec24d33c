#pragma once
// Experiments with body genes, as the tests of body genes use them: a short walker whose genome
// ends with leg length, hip spacing and hip range.
#include <string>

#include "support/experiments.hpp"

namespace evodyn::testing {

inline const char* kWalkerBodyGenes = R"(
[task]
name = "walker"
duration = 20.0

[body.genes]
hip_range = [0.3, 0.7]
leg_length = [10.0, 20.0]
hip_spacing = [8.0, 16.0]
)";

inline Config walker_with_body_genes() { return config_from_toml(kWalkerBodyGenes, "genes.toml"); }

}  // namespace evodyn::testing
