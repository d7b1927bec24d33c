#pragma once
// The bodies of the genomes of an experiment with body genes: the task's MJCF (the template)
// varied by a genome's decoded genes and compiled in memory. Identical gene values make an
// identical body, so bodies are cached by their gene values: a converged population compiles
// nothing. Shared by every episode of a model, and thread-safe.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "evodyn/base/computed_cache.hpp"
#include "evodyn/body/body_genes.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/tasks/walker/body.hpp"
#include "evodyn/tasks/walker/varied_insect.hpp"

namespace evodyn {

struct GenomeBody {
  SharedModel model;
  InsectLayout layout;
};

struct BodyBuildCounts {
  std::uint64_t built = 0;   // bodies made (template edit and compilation), failed ones included
  std::uint64_t reused = 0;  // bodies handed out from the cache
  double build_seconds = 0;  // spent making them, summed over threads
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
  BodyBuildCounts counts() const;

 private:
  std::shared_ptr<const GenomeBody> build(const std::vector<double>& gene_values) const;
  void check_against_template(const InsectLayout& template_layout, const std::string& config_source) const;

  BodyGenes genes_;
  std::string model_path_;
  std::filesystem::path template_file_;
  std::string template_xml_;
  // Bodies of a few generations of a large population: a compiled insect is about 23 kB.
  static constexpr std::size_t kCachedBodies = 1024;
  mutable ComputedCache<std::vector<double>, GenomeBody> cache_{kCachedBodies};
  mutable std::atomic<std::uint64_t> build_nanoseconds_{0};
};

}  // namespace evodyn
