#pragma once
// Experiments with body genes, as the tests of body genes use them: a short walker whose genome
// ends with leg length, hip spacing and hip range, and a short chemotaxis run whose genome ends
// with the sensor angle and the motor offset.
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

// configs/chemotaxis_body_genes.toml's genes on four starts of 30 time units.
inline const char* kChemotaxisBodyGenes = R"(
[task]
name = "chemotaxis"
duration = 30.0
start_count = 4

[body.genes]
motor_offset = [1.0, 5.0]
sensor_angle = [0.1745, 1.5707963]
)";

inline Config chemotaxis_with_body_genes() { return config_from_toml(kChemotaxisBodyGenes, "chemo_genes.toml"); }

}  // namespace evodyn::testing
