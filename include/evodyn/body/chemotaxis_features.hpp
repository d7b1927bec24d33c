#pragma once
// The numeric features of the chemotaxis agent a body gene may vary, with the bounds of a body it
// can build: the sensor angle and the motor offset (body/chemotaxis_generator.hpp).
#include <functional>
#include <span>
#include <vector>

#include "evodyn/body/body_feature.hpp"
#include "evodyn/body/body_genes.hpp"
#include "evodyn/body/chemotaxis_generator.hpp"

namespace evodyn {

struct ChemotaxisFeature : BodyFeature {
  std::function<void(ChemotaxisVariation&, double)> set;
  std::function<std::optional<double>(const ChemotaxisVariation&)> get;
};

// sensor_angle, motor_offset: the genome order of their genes.
const std::vector<ChemotaxisFeature>& chemotaxis_features();
// The same features as the table body genes of a chemotaxis experiment name.
const BodyFeatureTable& chemotaxis_feature_table();
// The variation that decoded values of genes of chemotaxis_feature_table() make (one per gene, in order).
ChemotaxisVariation chemotaxis_variation(const BodyGenes& genes, std::span<const double> values);

}  // namespace evodyn
