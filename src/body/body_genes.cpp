#include "evodyn/body/body_genes.hpp"

#include "evodyn/base/error.hpp"
#include "evodyn/base/number_format.hpp"

namespace evodyn {

void BodyGenes::declare_keys(Schema& schema) {
  for (const auto& feature : insect_features()) {
    KeySpec spec{"body.genes." + feature.name, ValueType::DoubleList, std::vector<double>{},
                 "Body gene [lo, hi]: evolve this feature of the MJCF with the controller (evodyn body's " +
                     feature.option + "); [] (the default): the MJCF's own"};
    spec.omitted_at_default = true;
    schema.add(std::move(spec));
  }
}

BodyGenes BodyGenes::from_config(const Config& config) {
  BodyGenes declared;
  std::string all_legs;  // the key of a leg_length gene, which per-segment genes would contradict
  for (const auto& feature : insect_features()) {
    const std::string key = "body.genes." + feature.name;
    if (!config.schema().find(key)) continue;
    const auto& range = config.get_list(key);
    if (range.empty()) continue;
    const std::string where = config.source() + ": " + key + ": ";
    if (range.size() != 2 || !(range[0] < range[1]))
      throw Error(where + "must be [lo, hi] with lo < hi (or [] for no gene)");
    for (const double end : range)
      if (const std::string problem = feature_value_problem(feature, end); !problem.empty())
        throw Error(where + problem);
    if (feature.name == "leg_length") all_legs = key;
    else if (!all_legs.empty() && feature.name.rfind("leg_length_", 0) == 0)
      throw Error(where + "conflicts with " + all_legs + " (one gene for every leg, or one per segment)");
    declared.genes_.push_back({&feature, {range[0], range[1]}});
  }
  return declared;
}

std::vector<ParamSpec> BodyGenes::parameters() const {
  std::vector<ParamSpec> specs;
  for (const auto& gene : genes_) specs.push_back({"body." + gene.feature->name, ParamKind::BodyFeature, gene.range});
  return specs;
}

InsectVariation BodyGenes::variation(std::span<const double> values) const {
  if (values.size() != genes_.size())
    throw Error("body genes: got " + std::to_string(values.size()) + " values for " + std::to_string(genes_.size()) +
                " genes");
  InsectVariation variation;
  for (std::size_t g = 0; g < genes_.size(); ++g) genes_[g].feature->set(variation, values[g]);
  return variation;
}

std::string BodyGenes::describe(std::span<const double> values) const {
  std::string text;
  for (std::size_t g = 0; g < genes_.size() && g < values.size(); ++g)
    text += (g ? ", " : "") + genes_[g].feature->name + " " + format_shortest(values[g]);
  return text;
}

void BodyGenes::add_to(Fingerprint& fingerprint) const {
  for (const auto& gene : genes_) {
    fingerprint.add(gene.feature->name.data(), gene.feature->name.size() + 1);  // with its terminator: names never run together
    fingerprint.add(std::vector<double>{gene.range.lo, gene.range.hi});
  }
}

}  // namespace evodyn
