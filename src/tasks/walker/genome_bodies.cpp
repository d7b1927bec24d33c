#include "evodyn/tasks/walker/genome_bodies.hpp"

#include <algorithm>
#include <chrono>

#include "evodyn/base/number_format.hpp"
#include "evodyn/base/read_file.hpp"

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
    for (const double end : {gene.range.lo, gene.range.hi}) {
      InsectVariation variation;
      gene.feature->set(variation, end);
      try {
        compile_insect(generate_insect(template_xml_, model_path_, variation), model_path_, template_file_);
      } catch (const Error& e) {
        throw Error(where + "the body at " + format_shortest(end) + " fails: " + e.what());
      }
    }
  }
}

std::string GenomeBodies::xml(std::span<const double> gene_values) const {
  return generate_insect(template_xml_, model_path_, genes_.variation(gene_values));
}

VariedInsect GenomeBodies::checked_insect(std::span<const double> gene_values, const std::string& name) const {
  VariedInsect insect{xml(gene_values), {}};
  insect.legs = compile_insect(insect.xml, name, template_file_).layout.labels();
  return insect;
}

std::shared_ptr<const GenomeBody> GenomeBodies::body(std::span<const double> gene_values) const {
  return cache_.get(std::vector<double>(gene_values.begin(), gene_values.end()),
                    [this](const std::vector<double>& values) { return build(values); });
}

std::shared_ptr<const GenomeBody> GenomeBodies::build(const std::vector<double>& gene_values) const {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    const auto spent = std::chrono::steady_clock::now() - start;
    build_nanoseconds_ += static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(spent).count());
  };
  const std::string name = model_path_ + " with body genes " + genes_.describe(gene_values);
  try {
    CompiledInsect insect = compile_insect(xml(gene_values), name, template_file_);
    auto body = std::make_shared<GenomeBody>(GenomeBody{SharedModel(std::move(insect.model)), std::move(insect.layout)});
    elapsed();
    return body;
  } catch (const Error& e) {
    elapsed();
    const std::string what = e.what();
    throw EpisodeDiverged(what.rfind(name, 0) == 0 ? what : name + ": " + what);
  }
}

BodyBuildCounts GenomeBodies::counts() const {
  const auto cached = cache_.counts();
  return {cached.misses, cached.hits, static_cast<double>(build_nanoseconds_.load()) * 1e-9};
}

}  // namespace evodyn
