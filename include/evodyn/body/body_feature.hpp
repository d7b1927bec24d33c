#pragma once
// A numeric feature of a task's body that a body gene may vary, with the bounds of a body it can
// build. Each kind of body lists its own features in a table (the insect's:
// body/insect_features.hpp; the chemotaxis agent's: body/chemotaxis_features.hpp); body genes
// (body/body_genes.hpp) declare, check, encode and describe genes of any table alike, so a task
// kind that gains body genes writes only its table and how a feature's value edits its MJCF.
#include <optional>
#include <string>
#include <vector>

namespace evodyn {

struct BodyFeature {
  std::string name;             // as a body gene names it: leg_length, sensor_angle, ...
  std::string meaning;          // what the feature is, for the help of its body.genes key
  bool zero_allowed = false;    // values are positive, or also zero
  std::optional<double> max;    // and at most this, when set
  std::string max_meaning;      // what the maximum is, for errors
  // A feature a gene of this one cannot be declared with (leg_length_2 with leg_length), and why.
  std::string excludes;
  std::string excludes_reason;
};

// The features of one kind of body, in the order their genes take in a genome.
using BodyFeatureTable = std::vector<const BodyFeature*>;

// Why `value` cannot be the feature's value ("must be a positive number, got -1"), or empty.
std::string feature_value_problem(const BodyFeature& feature, double value);

}  // namespace evodyn
