#include "evodyn/body/body_genes.hpp"

#include "evodyn/base/error.hpp"
#include "evodyn/base/number_format.hpp"

namespace evodyn {

void BodyGenes::declare_keys(Schema& schema, const BodyFeatureTable& table) {
  for (const BodyFeature* feature : table) {
    KeySpec spec{"body.genes." + feature->name, ValueType::DoubleList, std::vector<double>{},
                 "Body gene [lo, hi]: evolve this feature of the MJCF with the controller (" + feature->meaning +
                     "); [] (the default): the MJCF's own"};
    spec.omitted_at_default = true;
    schema.add(std::move(spec));
  }
}

BodyGenes BodyGenes::from_config(const Config& config, const BodyFeatureTable& table) {
  BodyGenes declared;
  declared.table_ = &table;
  for (std::size_t index = 0; index < table.size(); ++index) {
    const BodyFeature& feature = *table[index];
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
    for (const BodyGene& earlier : declared.genes_)
      if (earlier.feature->name == feature.excludes)
        throw Error(where + "conflicts with " + earlier.key() + " (" + feature.excludes_reason + ")");
    declared.genes_.push_back({&feature, index, {range[0], range[1]}});
  }
  return declared;
}

const BodyFeatureTable& BodyGenes::table() const {
  static const BodyFeatureTable none;
  return table_ ? *table_ : none;
}

std::vector<ParamSpec> BodyGenes::parameters() const {
  std::vector<ParamSpec> specs;
  for (const auto& gene : genes_) specs.push_back({"body." + gene.feature->name, ParamKind::BodyFeature, gene.range});
  return specs;
}

void BodyGenes::for_each(std::span<const double> values,
                         const std::function<void(const BodyGene&, double)>& visit) const {
  if (values.size() != genes_.size())
    throw Error("body genes: got " + std::to_string(values.size()) + " values for " + std::to_string(genes_.size()) +
                " genes");
  for (std::size_t g = 0; g < genes_.size(); ++g) visit(genes_[g], values[g]);
}

void BodyGenes::check_range_ends(const std::string& config_source,
                                 const std::function<void(const BodyGene&, double)>& build) const {
  for (const BodyGene& gene : genes_)
    for (const double end : {gene.range.lo, gene.range.hi}) {
      try {
        build(gene, end);
      } catch (const Error& e) {
        throw Error(config_source + ": " + gene.key() + ": the body at " + format_shortest(end) + " fails: " + e.what());
      }
    }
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
