#include "evodyn/replay/replay.hpp"

#include "evodyn/base/error.hpp"
#include "evodyn/replay/trace_table.hpp"

namespace evodyn {
namespace {

bool is_walker(const std::string& task) { return task == "leg" || task == "walker"; }

}  // namespace

void replay_genome(const GenomeRecord& genome, const ReplayOptions& options) {
  const std::string& task = genome.config.task_name();
  if (task == "chemotaxis") return replay_chemotaxis(genome, options);
  if (is_walker(task)) return replay_walker(genome, options);
  if (task == "walker3d") return replay_walker3d(genome, options);
  throw Error("task '" + task + "' has no replay");
}

TraceTable play_trial(const GenomeRecord& genome, const PlayOptions& options) {
  const std::string& task = genome.config.task_name();
  if (task == "chemotaxis") return play_chemotaxis_trial(genome, options);
  if (is_walker(task)) return play_walker_trial(genome, options);
  if (task == "walker3d") return play_walker3d_trial(genome, options);
  throw Error("task '" + task + "' has no replay");
}

}  // namespace evodyn
