#pragma once
// The bodies of the genomes of a leg or walker experiment with body genes: the task's MJCF (the
// template) varied by a genome's decoded genes as `evodyn body` varies it, compiled in memory and
// cached by the gene values (tasks/genome_body_cache.hpp). Shared by every episode of a model,
// and thread-safe.
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "evodyn/body/body_genes.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/tasks/genome_body_cache.hpp"
#include "evodyn/tasks/walker/body.hpp"
#include "evodyn/tasks/walker/varied_insect.hpp"

namespace evodyn {

struct GenomeBody {
  SharedModel model;
  InsectLayout layout;
};

class GenomeBodies {
 public:
  // Checks the genes against the template `model_path` (as the config names it), whose legs are
  // `template_layout`; `config_source` names the config in errors: a gene must name a feature the
  // template has, and each end of its range must make a body that loads as a walker.
  GenomeBodies(BodyGenes genes, const std::string& model_path, const InsectLayout& template_layout,
               const std::string& config_source);

  const BodyGenes& genes() const { return genes_; }
  // The MJCF of the body these gene values make.
  std::string xml(std::span<const double> gene_values) const;
  // That MJCF, checked as `evodyn body` checks what it writes; Error names `name`.
  VariedInsect checked_insect(std::span<const double> gene_values, const std::string& name) const;
  // That body compiled, from the cache; EpisodeDiverged naming the genes when it cannot be built
  // (the run gives the genome the worst error and counts it).
  std::shared_ptr<const GenomeBody> body(std::span<const double> gene_values) const;
  BodyBuildCounts counts() const { return cache_.counts(); }

 private:
  void check_against_template(const InsectLayout& template_layout, const std::string& config_source) const;

  BodyGenes genes_;
  std::string model_path_;
  std::filesystem::path template_file_;
  std::string template_xml_;
  // Bodies of a few generations of a large population: a compiled insect is about 23 kB.
  static constexpr std::size_t kCachedBodies = 1024;
  GenomeBodyCache<GenomeBody> cache_{kCachedBodies};
};

}  // namespace evodyn
