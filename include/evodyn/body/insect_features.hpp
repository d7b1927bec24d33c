#pragma once
// The numeric features of an insect variation, each with the bounds of a body it can build: what
// `evodyn body` checks its options against and what a body gene of an experiment may vary. One
// table, so that an option and a gene of the same feature accept the same values.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "evodyn/body/insect_generator.hpp"

namespace evodyn {

struct InsectFeature {
  std::string name;    // as a body gene names it: leg_length, leg_length_2, hip_range, ...
  std::string option;  // as errors about an InsectVariation name it: evodyn body's option
  bool zero_allowed = false;    // values are positive, or also zero
  std::optional<double> max;    // and at most this, when set
  std::string max_meaning;      // what the maximum is, for errors
  std::function<void(InsectVariation&, double)> set;
  std::function<std::optional<double>(const InsectVariation&)> get;
};

// Every numeric feature, in the order evodyn body documents its options; per-segment leg lengths
// (leg_length_1 for the front segment ... leg_length_5) follow leg_length.
const std::vector<InsectFeature>& insect_features();
// The feature of that name, or null.
const InsectFeature* find_insect_feature(const std::string& name);
// Why `value` cannot be the feature's value ("must be a positive number, got -1"), or empty.
std::string feature_value_problem(const InsectFeature& feature, double value);

}  // namespace evodyn
