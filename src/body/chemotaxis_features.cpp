#include "evodyn/body/chemotaxis_features.hpp"

#include <numbers>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

using Field = std::optional<double> ChemotaxisVariation::*;

ChemotaxisFeature field_feature(const char* name, const char* meaning, Field field) {
  ChemotaxisFeature f;
  f.name = name;
  f.meaning = meaning;
  f.set = [field](ChemotaxisVariation& v, double value) { v.*field = value; };
  f.get = [field](const ChemotaxisVariation& v) { return v.*field; };
  return f;
}

std::vector<ChemotaxisFeature> make_features() {
  std::vector<ChemotaxisFeature> features;
  ChemotaxisFeature angle = field_feature(
      "sensor_angle", "radians either side of the midline where the sensor sites sit; the MJCF's is 0.7854, 45 degrees",
      &ChemotaxisVariation::sensor_angle);
  // Past the side of the body the sensors would face backwards: forward and back would swap.
  angle.max = std::numbers::pi / 2;
  angle.max_meaning = "the sensor angle must be at most pi/2 radians (1.5707963)";
  features.push_back(angle);
  // The largest offset, the body radius, is the template's and is checked against its MJCF
  // (tasks/chemotaxis/genome_bodies.hpp): the table knows no body.
  features.push_back(field_feature(
      "motor_offset", "lateral distance of the motor sites from the midline, the turning lever arm; at most the body "
      "radius, the MJCF's own (5)", &ChemotaxisVariation::motor_offset));
  return features;
}

}  // namespace

const std::vector<ChemotaxisFeature>& chemotaxis_features() {
  static const std::vector<ChemotaxisFeature> features = make_features();
  return features;
}

const BodyFeatureTable& chemotaxis_feature_table() {
  static const BodyFeatureTable table = [] {
    BodyFeatureTable features;
    for (const auto& feature : chemotaxis_features()) features.push_back(&feature);
    return features;
  }();
  return table;
}

ChemotaxisVariation chemotaxis_variation(const BodyGenes& genes, std::span<const double> values) {
  if (&genes.table() != &chemotaxis_feature_table()) throw Error("body genes: not the genes of a chemotaxis agent");
  ChemotaxisVariation variation;
  genes.for_each(values,
                 [&](const BodyGene& gene, double value) { chemotaxis_features().at(gene.index).set(variation, value); });
  return variation;
}

}  // namespace evodyn
