#pragma once
// The numeric features of an insect variation, each with the bounds of a body it can build: what
// `evodyn body` checks its options against and what a body gene of an experiment may vary. One
// table, so that an option and a gene of the same feature accept the same values.
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evodyn/body/body_feature.hpp"
#include "evodyn/body/body_genes.hpp"
#include "evodyn/body/insect_generator.hpp"

namespace evodyn {

struct InsectFeature : BodyFeature {
  std::string option;  // as errors about an InsectVariation name it: evodyn body's option
  std::function<void(InsectVariation&, double)> set;
  std::function<std::optional<double>(const InsectVariation&)> get;
};

// Every numeric feature, in the order evodyn body documents its options; per-segment leg lengths
// (leg_length_1 for the front segment ... leg_length_5) follow leg_length.
const std::vector<InsectFeature>& insect_features();
// The same features as the table body genes of a leg or walker experiment name.
const BodyFeatureTable& insect_feature_table();
// The feature of that name, or null.
const InsectFeature* find_insect_feature(const std::string& name);
// The variation that decoded values of genes of insect_feature_table() make (one per gene, in order).
InsectVariation insect_variation(const BodyGenes& genes, std::span<const double> values);

}  // namespace evodyn
