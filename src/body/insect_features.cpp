#include "evodyn/body/insect_features.hpp"

#include <numbers>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

using Field = std::optional<double> InsectVariation::*;

InsectFeature field_feature(const char* name, const char* option, Field field, bool zero_allowed = false) {
  InsectFeature f;
  f.name = name;
  f.option = option;
  f.meaning = std::string("evodyn body's ") + option;
  f.zero_allowed = zero_allowed;
  f.set = [field](InsectVariation& v, double value) { v.*field = value; };
  f.get = [field](const InsectVariation& v) { return v.*field; };
  return f;
}

InsectFeature segment_length_feature(int segment) {
  InsectFeature f;
  f.name = "leg_length_" + std::to_string(segment);
  f.option = "leg length of segment " + std::to_string(segment);
  f.meaning = "evodyn body's " + f.option;
  // One gene for all legs and one for some of them would set the same lengths twice.
  f.excludes = "leg_length";
  f.excludes_reason = "one gene for every leg, or one per segment";
  f.set = [segment](InsectVariation& v, double value) { v.segment_leg_length[segment] = value; };
  f.get = [segment](const InsectVariation& v) -> std::optional<double> {
    const auto it = v.segment_leg_length.find(segment);
    return it == v.segment_leg_length.end() ? std::nullopt : std::optional<double>(it->second);
  };
  return f;
}

std::vector<InsectFeature> make_features() {
  std::vector<InsectFeature> features;
  features.push_back(field_feature("leg_length", "--leg-length", &InsectVariation::leg_length));
  for (int segment = 1; segment <= kMaxLegsPerSide; ++segment) features.push_back(segment_length_feature(segment));
  features.push_back(field_feature("hip_spacing", "--hip-spacing", &InsectVariation::hip_spacing));
  features.push_back(field_feature("hip_width", "--hip-width", &InsectVariation::hip_width));
  features.push_back(field_feature("torso_mass", "--torso-mass", &InsectVariation::torso_mass));
  features.push_back(field_feature("velocity_decay", "--velocity-decay", &InsectVariation::velocity_decay, true));
  features.push_back(field_feature("foot_mass", "--foot-mass", &InsectVariation::foot_mass));
  InsectFeature range = field_feature("hip_range", "--range", &InsectVariation::hip_range);
  // A wider limit would let a leg swing past the lateral axis, where forward and back swap.
  range.max = std::numbers::pi / 2;
  range.max_meaning = "the hip limit must be at most pi/2 radians";
  features.push_back(range);
  features.push_back(field_feature("stance_force", "--stance-force", &InsectVariation::stance_force));
  features.push_back(field_feature("swing_acceleration", "--swing-acceleration", &InsectVariation::swing_acceleration));
  features.push_back(field_feature("swing_speed", "--swing-speed", &InsectVariation::swing_speed, true));
  return features;
}

}  // namespace

const std::vector<InsectFeature>& insect_features() {
  static const std::vector<InsectFeature> features = make_features();
  return features;
}

const InsectFeature* find_insect_feature(const std::string& name) {
  for (const auto& feature : insect_features())
    if (feature.name == name) return &feature;
  return nullptr;
}

const BodyFeatureTable& insect_feature_table() {
  static const BodyFeatureTable table = [] {
    BodyFeatureTable features;
    for (const auto& feature : insect_features()) features.push_back(&feature);
    return features;
  }();
  return table;
}

InsectVariation insect_variation(const BodyGenes& genes, std::span<const double> values) {
  if (&genes.table() != &insect_feature_table()) throw Error("body genes: not the genes of an insect");
  InsectVariation variation;
  genes.for_each(values, [&](const BodyGene& gene, double value) { insect_features().at(gene.index).set(variation, value); });
  return variation;
}

}  // namespace evodyn
