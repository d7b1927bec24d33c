#pragma once
// Body genes: the features of a task's MJCF that an experiment evolves together with its
// controller, declared in its config as ranges,
//     [body.genes]
//     leg_length = [10.0, 20.0]
// (the key body.genes.leg_length). Each gene is one more parameter of the genome, after the
// controller's, named body.<feature> and encoded in its own range; its decoded value sets that
// feature of the task's MJCF. Which features exist is the task kind's table
// (body/body_feature.hpp): the insect's for leg and walker experiments, the agent's for chemotaxis.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "evodyn/base/fingerprint.hpp"
#include "evodyn/body/body_feature.hpp"
#include "evodyn/config/config.hpp"
#include "evodyn/genome/encoding.hpp"

namespace evodyn {

struct BodyGene {
  const BodyFeature* feature = nullptr;
  std::size_t index = 0;  // of the feature in its table
  Interval range;
  std::string key() const { return "body.genes." + feature->name; }  // its config key
};

class BodyGenes {
 public:
  // The body.genes.* keys, one per feature of the table, empty (no gene) by default and then
  // never saved.
  static void declare_keys(Schema& schema, const BodyFeatureTable& table);
  // The genes a config declares, in the order of the table's features; Error naming the config
  // file and the key for a range that is not [lo, hi] with lo < hi, a value no body can have, or
  // genes that exclude each other.
  static BodyGenes from_config(const Config& config, const BodyFeatureTable& table);

  bool empty() const { return genes_.empty(); }
  std::size_t size() const { return genes_.size(); }
  const std::vector<BodyGene>& genes() const { return genes_; }
  const BodyFeatureTable& table() const;  // the features the genes name
  // One parameter per gene: body.<feature>, of kind BodyFeature, in the gene's range.
  std::vector<ParamSpec> parameters() const;
  // Calls visit(gene, value) for each gene with its decoded value (one per gene, in order);
  // Error for another count of values.
  void for_each(std::span<const double> values, const std::function<void(const BodyGene&, double)>& visit) const;
  // Calls build(gene, end) for each end of each gene's range (the other genes at the template's
  // values): a range end whose body build refuses is Error naming `config_source` and the key.
  void check_range_ends(const std::string& config_source,
                        const std::function<void(const BodyGene&, double)>& build) const;
  // "leg_length 12.5, hip_range 0.4": the values as a person reads them.
  std::string describe(std::span<const double> values) const;
  // Adds the declaration (names and ranges).
  void add_to(Fingerprint& fingerprint) const;

 private:
  const BodyFeatureTable* table_ = nullptr;
  std::vector<BodyGene> genes_;
};

}  // namespace evodyn
