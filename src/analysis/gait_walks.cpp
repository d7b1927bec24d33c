#include "evodyn/analysis/gait_walks.hpp"

#include "evodyn/analysis/gait_tally.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/base/rng.hpp"
#include "evodyn/tasks/walker3d/trace.hpp"

namespace evodyn {

GaitWalks::GaitWalks(GenomeRecord genome, const std::string& source, const GaitWalkSettings& settings,
                     const std::function<void(Config&)>& overrides)
    : genome_(std::move(genome)), source_(source), settings_(settings) {
  const std::string& task = genome_.config.task_name();
  if (task != "walker" && task != "walker3d" && task != "leg")
    throw Error(source_ + ": a '" + task + "' genome; gait analysis needs a walker, walker3d or leg genome");
  if (overrides) overrides(genome_.config);
  if (genome_.config.task_name() == "walker3d") physical_ = load_walker3d_model(genome_.config);
  else planar_ = load_walker_model(genome_.config);
  duration_ = settings_.duration > 0.0 ? settings_.duration : genome_.config.get_double("task.duration");
  options_ = {.transient = settings_.transient.value_or(0.25 * duration_), .tripod_tolerance = settings_.tolerance};
}

GaitWalk GaitWalks::walk(std::uint64_t k) const {
  Rng rng(draw_seed(settings_.seed, k));
  if (physical_) {
    Walk3dTrace walk = trace_walk3d(*physical_, genome_.parameters, rng, settings_.lesion, duration_);
    return {std::move(walk.gait), walk.sensors, walk.record.distance};
  }
  WalkTrace walk = trace_walk(*planar_, genome_.parameters, rng, settings_.lesion, duration_);
  return {std::move(walk.gait), walk.sensors, walk.distance};
}

nlohmann::json GaitWalks::report(const GaitWalk& first, std::span<const GaitSummary> summaries) const {
  nlohmann::json j = gait_to_json(summaries.front());
  j["genome"] = source_;
  j["model"] = genome_.config.get_string("task.model");
  j["seed"] = settings_.seed;
  j["duration"] = duration_;
  j["transient"] = options_.transient;
  j["sensors"] = first.sensors;
  j["distance"] = first.distance;
  if (summaries.size() > 1) j["walks"] = tally_to_json(tally_gaits(summaries));
  return j;
}

}  // namespace evodyn
