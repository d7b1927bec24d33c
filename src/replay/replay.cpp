#include "evodyn/replay/replay.hpp"

#include "evodyn/base/error.hpp"

namespace evodyn {

void replay_genome(const GenomeRecord& genome, const ReplayOptions& options) {
  const std::string& task = genome.config.task_name();
  if (task == "chemotaxis") return replay_chemotaxis(genome, options);
  if (task == "leg" || task == "walker") return replay_walker(genome, options);
  throw Error("task '" + task + "' has no replay");
}

}  // namespace evodyn
