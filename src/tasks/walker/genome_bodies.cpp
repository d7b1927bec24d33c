#include "evodyn/tasks/walker/genome_bodies.hpp"

#include <algorithm>

#include "evodyn/base/read_file.hpp"
#include "evodyn/body/insect_features.hpp"

namespace evodyn {
namespace {

int segments_per_side(const InsectLayout& layout) {
  int segments = 0;
  for (const auto& leg : layout.legs) segments = std::max(segments, leg.segment);
  return segments;
}

}  // namespace

GenomeBodies::GenomeBodies(BodyGenes genes, const std::string& model_path, const InsectLayout& template_layout,
                           const std::string& config_source)
    : genes_(std::move(genes)),
      model_path_(model_path),
      template_file_(std::filesystem::absolute(resolve_model_path(model_path))),
      template_xml_(read_file(template_file_)) {
  check_against_template(template_layout, config_source);
}

void GenomeBodies::check_against_template(const InsectLayout& template_layout, const std::string& config_source) const {
  const int segments = segments_per_side(template_layout);
  for (const BodyGene& gene : genes_.genes()) {
    const std::string where = config_source + ": " + gene.key() + ": ";
    const std::string& name = gene.feature->name;
    if (name.rfind("leg_length_", 0) == 0 && std::stoi(name.substr(11)) > segments)
      throw Error(where + model_path_ + " has " + std::to_string(segments) + " segments of legs");
    if (name == "hip_spacing" && segments < 2)
      throw Error(where + model_path_ + " has one segment of legs: no spacing between segments to evolve");
  }
  genes_.check_range_ends(config_source, [&](const BodyGene& gene, double end) {
    InsectVariation variation;
    insect_features().at(gene.index).set(variation, end);
    compile_insect(generate_insect(template_xml_, model_path_, variation), model_path_, template_file_);
  });
}

std::string GenomeBodies::xml(std::span<const double> gene_values) const {
  return generate_insect(template_xml_, model_path_, insect_variation(genes_, gene_values));
}

VariedInsect GenomeBodies::checked_insect(std::span<const double> gene_values, const std::string& name) const {
  VariedInsect insect{xml(gene_values), {}};
  insect.legs = compile_insect(insect.xml, name, template_file_).layout.labels();
  return insect;
}

std::shared_ptr<const GenomeBody> GenomeBodies::body(std::span<const double> gene_values) const {
  return cache_.get(
      gene_values,
      [this](const std::vector<double>& values) { return model_path_ + " with body genes " + genes_.describe(values); },
      [this](const std::vector<double>& values, const std::string& name) {
        CompiledInsect insect = compile_insect(xml(values), name, template_file_);
        return GenomeBody{SharedModel(std::move(insect.model)), std::move(insect.layout)};
      });
}

}  // namespace evodyn
