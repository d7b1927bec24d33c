#include "evodyn/experiment/score.hpp"

#include "evodyn/eval/rescore.hpp"
#include "evodyn/experiment/experiment.hpp"

namespace evodyn {

nlohmann::json score_genome(const GenomeRecord& genome, const std::string& source, TaskCatalog catalog,
                            const ScoreOptions& options) {
  Config config = options.as_evolved ? genome.config : genome.config.for_scoring();
  if (options.overrides) options.overrides(config);
  const auto evaluator =
      make_evaluator(options.evaluators, config, load_task_model(config, catalog), options.threads);
  const Rescore r = rescore(*evaluator, genome.parameters, options.seed, options.draws);
  nlohmann::json j = {{"genome", source},         {"task", config.task_name()}, {"as_evolved", options.as_evolved},
                      {"draws", options.draws},   {"seed", options.seed},       {"mean", r.mean},
                      {"std", r.std},             {"diverged", r.diverged},     {"single_draw", genome.error}};
  if (config.schema().find("task.model")) j["model"] = config.get_string("task.model");
  return j;
}

}  // namespace evodyn
