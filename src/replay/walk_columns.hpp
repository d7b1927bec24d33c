#pragma once
// What the replays of the planar and the 3-D walkers share: each leg's angle and foot columns,
// the random stream of a replay's walk k, and summary.json.
#include <cstdint>
#include <nlohmann/json.hpp>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/io/plot.hpp"
#include "evodyn/replay/replay.hpp"
#include "evodyn/replay/trace_table.hpp"
#include "evodyn/tasks/walker/trace.hpp"

namespace evodyn {

// angle_<leg> for every leg, then foot_down_<leg>.
inline void add_leg_columns(TraceTable& table, const GaitTrace& gait) {
  for (std::size_t leg = 0; leg < gait.legs.size(); ++leg) table.add("angle_" + gait.legs[leg], column_of(gait.leg_angle, leg));
  for (std::size_t leg = 0; leg < gait.legs.size(); ++leg) table.add("foot_down_" + gait.legs[leg], column_of(gait.foot_down, leg));
}

// Writes summary.json: `summary` (what the body adds) with the genome's task and body, the
// replay's settings and its walks. Returns whether the figures can be drawn (false, after a
// warning, without gnuplot).
inline bool write_walk_summary(nlohmann::json summary, const GenomeRecord& genome, const ReplayOptions& options,
                               nlohmann::json walks) {
  summary["task"] = genome.config.task_name();
  summary["model"] = genome.config.get_string("task.model");
  summary["lesion"] = options.lesion_sensors;
  summary["seed"] = options.seed;
  summary["walks"] = std::move(walks);
  write_file_atomically(options.out / "summary.json", summary.dump(2) + "\n");
  if (gnuplot_available()) return true;
  if (options.warn) options.warn("gnuplot not found, figures skipped");
  return false;
}

}  // namespace evodyn
