#pragma once
// The bodies of the genomes of a chemotaxis experiment with body genes: the task's MJCF (the
// template) with its sensor or motor sites moved by a genome's decoded genes
// (body/chemotaxis_generator.hpp), compiled in memory and cached by the gene values
// (tasks/genome_body_cache.hpp). As for the template, a genome's body is simulated without its
// display-only geoms and shown to observers whole. Shared by every episode of a model, and
// thread-safe.
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "evodyn/body/body_genes.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/tasks/genome_body_cache.hpp"

namespace evodyn {

struct ChemotaxisGenomeBody {
  SharedModel simulation;  // without the display-only geoms
};

class ChemotaxisGenomeBodies {
 public:
  // Checks the genes against the template `model_path` (as the config names it), whose body has
  // `body_radius` and whose network reads `sensor_sites`; `config_source` names the config in
  // errors: a motor offset beyond the body radius, a sensor angle no site of the network reads
  // (the single-sensor architectures sense at the midline), a range end whose body does not
  // compile.
  ChemotaxisGenomeBodies(BodyGenes genes, const std::string& model_path, double body_radius,
                         const std::vector<std::string>& sensor_sites, const std::string& config_source);

  const BodyGenes& genes() const { return genes_; }
  // The MJCF of the body these gene values make, display-only geoms included; Error for values
  // no body of this template can have (a motor offset past the body radius).
  std::string xml(std::span<const double> gene_values) const;
  // That MJCF, checked to compile whole as MuJoCo loads a file; Error names `name`.
  std::string checked_xml(std::span<const double> gene_values, const std::string& name) const;
  // That MJCF compiled whole, as observers see it (not cached: only played genomes are shown).
  SharedModel display_model(std::span<const double> gene_values) const;
  // That body compiled for simulation, from the cache; EpisodeDiverged naming the genes when it
  // cannot be built (the run gives the genome the worst error and counts it).
  std::shared_ptr<const ChemotaxisGenomeBody> body(std::span<const double> gene_values) const;
  BodyBuildCounts counts() const { return cache_.counts(); }

 private:
  std::string name_of(std::span<const double> gene_values) const;
  std::string offset_problem(double offset) const;  // empty: the offset is within the body

  BodyGenes genes_;
  std::string model_path_;
  std::filesystem::path template_file_;
  std::string template_xml_;
  double body_radius_;
  // As many as the walker keeps (README: the last 1,024 per process): two generations of the
  // paper's population of 500 even if every genome had a body of its own.
  static constexpr std::size_t kCachedBodies = 1024;
  GenomeBodyCache<ChemotaxisGenomeBody> cache_{kCachedBodies};
};

}  // namespace evodyn
