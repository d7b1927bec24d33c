#pragma once
// Body genes: the features of an insect MJCF that an experiment evolves together with its
// controller, declared in its config as ranges,
//     [body.genes]
//     leg_length = [10.0, 20.0]
// (the key body.genes.leg_length). Each gene is one more parameter of the genome, after the
// controller's, named body.<feature> and encoded in its own range; its decoded value sets that
// feature of the task's MJCF (body/insect_generator.hpp).
#include <span>
#include <string>
#include <vector>

#include "evodyn/base/fingerprint.hpp"
#include "evodyn/body/insect_features.hpp"
#include "evodyn/config/config.hpp"
#include "evodyn/genome/encoding.hpp"

namespace evodyn {

struct BodyGene {
  const InsectFeature* feature = nullptr;
  Interval range;
  std::string key() const { return "body.genes." + feature->name; }  // its config key
};

class BodyGenes {
 public:
  // The body.genes.* keys, one per feature, empty (no gene) by default and then never saved.
  static void declare_keys(Schema& schema);
  // The genes a config declares, in the order of the features; Error naming the config file and
  // the key for a range that is not [lo, hi] with lo < hi, a value no body can have, or genes
  // that contradict each other.
  static BodyGenes from_config(const Config& config);

  bool empty() const { return genes_.empty(); }
  std::size_t size() const { return genes_.size(); }
  const std::vector<BodyGene>& genes() const { return genes_; }
  // One parameter per gene: body.<feature>, of kind BodyFeature, in the gene's range.
  std::vector<ParamSpec> parameters() const;
  // The variation that decoded gene values (one per gene, in order) make.
  InsectVariation variation(std::span<const double> values) const;
  // "leg_length 12.5, hip_range 0.4": the values as a person reads them.
  std::string describe(std::span<const double> values) const;
  // Adds the declaration (names and ranges).
  void add_to(Fingerprint& fingerprint) const;

 private:
  std::vector<BodyGene> genes_;
};

}  // namespace evodyn
