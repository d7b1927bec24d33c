// `evodyn replay` for the walker3d task: per start, trace_<k>.csv (one row per control step:
// time, the body's distance along its start heading, across it, its height and attitude, the
// belly off the floor, leg angles, foot states), the gait diagram, and summary.json with each
// walk's record (falls, slip, largest roll and pitch, heading drift) and gait analysis.

#include "evodyn/analysis/gait.hpp"
#include "evodyn/base/rng.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/io/plot.hpp"
#include "evodyn/replay/replay.hpp"
#include "evodyn/replay/trace_table.hpp"
#include "evodyn/tasks/walker3d/record_json.hpp"
#include "evodyn/tasks/walker3d/trace.hpp"
#include "walk_columns.hpp"

namespace evodyn {
namespace {

TraceTable walk3d_table(const Walk3dTrace& walk) {
  const GaitTrace& g = walk.gait;
  TraceTable table;
  table.add("time", g.time);
  table.add("distance", g.body_x);
  table.add("velocity", g.body_velocity);
  table.add("sideways", walk.sideways);
  table.add("height", walk.height);
  table.add("roll", walk.roll);
  table.add("pitch", walk.pitch);
  table.add("yaw", walk.yaw);
  table.add("stable", std::vector<double>(g.stable.begin(), g.stable.end()));
  add_leg_columns(table, g);
  return table;
}

}  // namespace

void replay_walker3d(const GenomeRecord& genome, const ReplayOptions& options) {
  if (!options.starts.empty()) throw Error("walker3d replay: --start is not supported; use --starts N --seed S");
  const auto model = load_walker3d_model(genome.config);
  const int count = std::max(1, options.random_starts);
  nlohmann::json walks = nlohmann::json::array();
  std::vector<Walk3dTrace> recordings;
  for (int k = 0; k < count; ++k) {
    throw_if_stop_requested();  // between whole files
    Rng rng(draw_seed(options.seed, static_cast<std::uint64_t>(k)));
    Walk3dTrace walk = trace_walk3d(*model, genome.parameters, rng, options.lesion_sensors, options.duration);
    const std::string name = "trace_" + std::to_string(k) + ".csv";
    const TraceTable table = walk3d_table(walk);
    write_file_atomically(options.out / name, table_csv_header(table) + table_csv_rows(table));
    const double duration = walk.gait.time.back();
    const GaitSummary gait = analyze_gait(walk.gait, GaitOptions{.transient = 0.25 * duration});
    nlohmann::json entry = record_json(walk.record, duration);
    entry["trace"] = name;
    entry["sensors"] = walk.sensors;
    entry["duration"] = duration;
    entry["gait"] = gait_to_json(gait);
    walks.push_back(std::move(entry));
    recordings.push_back(std::move(walk));
  }
  const nlohmann::json gravity = {{"gravity", genome.config.get_double("task.gravity")}};
  if (!write_walk_summary(gravity, genome, options, std::move(walks))) return;
  for (int k = 0; k < count; ++k) {
    throw_if_stop_requested();
    save_gait_diagram(recordings[k].gait, options.out / ("gait_" + std::to_string(k) + ".png"), "Gait (3-D insect)");
  }
}

TraceTable play_walker3d_trial(const GenomeRecord& genome, const PlayOptions& options) {
  const auto model = load_walker3d_model(genome.config);
  Rng rng(draw_seed(options.seed, options.trial));
  return walk3d_table(trace_walk3d(*model, genome.parameters, rng, options.lesion_sensors, 0.0));
}

}  // namespace evodyn
