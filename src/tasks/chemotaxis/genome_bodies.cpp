#include "evodyn/tasks/chemotaxis/genome_bodies.hpp"

#include <algorithm>

#include "evodyn/base/number_format.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/body/chemotaxis_features.hpp"

namespace evodyn {

ChemotaxisGenomeBodies::ChemotaxisGenomeBodies(BodyGenes genes, const std::string& model_path, double body_radius,
                                               const std::vector<std::string>& sensor_sites,
                                               const std::string& config_source)
    : genes_(std::move(genes)),
      model_path_(model_path),
      template_file_(std::filesystem::absolute(resolve_model_path(model_path))),
      template_xml_(read_file(template_file_)),
      body_radius_(body_radius) {
  const bool bilateral = std::find(sensor_sites.begin(), sensor_sites.end(), "sensor_left") != sensor_sites.end();
  for (const BodyGene& gene : genes_.genes()) {
    const std::string where = config_source + ": " + gene.key() + ": ";
    if (gene.feature->name == "motor_offset")
      if (const std::string problem = offset_problem(gene.range.hi); !problem.empty()) throw Error(where + problem);
    if (gene.feature->name == "sensor_angle" && !bilateral)
      throw Error(where + "the network senses at sensor_front only (task.architecture): no sensor angle to evolve");
  }
  genes_.check_range_ends(config_source, [&](const BodyGene& gene, double end) {
    ChemotaxisVariation variation;
    chemotaxis_features().at(gene.index).set(variation, end);
    load_simulation_model_from_string(generate_chemotaxis_body(template_xml_, model_path_, variation), model_path_,
                                      template_file_);
  });
}

std::string ChemotaxisGenomeBodies::offset_problem(double offset) const {
  // Beyond the rim a motor would push from outside the body it turns.
  if (offset <= body_radius_) return {};
  return "must be at most the body radius of " + model_path_ + " (" + format_shortest(body_radius_) + "), got " +
         format_shortest(offset);
}

std::string ChemotaxisGenomeBodies::xml(std::span<const double> gene_values) const {
  const ChemotaxisVariation variation = chemotaxis_variation(genes_, gene_values);
  // A genome file edited by hand may hold any value; the generator knows no body radius.
  if (variation.motor_offset)
    if (const std::string problem = offset_problem(*variation.motor_offset); !problem.empty())
      throw Error("motor_offset: " + problem);
  return generate_chemotaxis_body(template_xml_, model_path_, variation);
}

std::string ChemotaxisGenomeBodies::name_of(std::span<const double> gene_values) const {
  return model_path_ + " with body genes " + genes_.describe(gene_values);
}

std::string ChemotaxisGenomeBodies::checked_xml(std::span<const double> gene_values, const std::string& name) const {
  std::string text = xml(gene_values);
  load_model_from_string(text, name, template_file_);
  return text;
}

SharedModel ChemotaxisGenomeBodies::display_model(std::span<const double> gene_values) const {
  return load_model_from_string(xml(gene_values), name_of(gene_values), template_file_);
}

std::shared_ptr<const ChemotaxisGenomeBody> ChemotaxisGenomeBodies::body(std::span<const double> gene_values) const {
  return cache_.get(
      gene_values, [this](const std::vector<double>& values) { return name_of(values); },
      [this](const std::vector<double>& values, const std::string& name) {
        return ChemotaxisGenomeBody{SharedModel(load_simulation_model_from_string(xml(values), name, template_file_))};
      });
}

}  // namespace evodyn
