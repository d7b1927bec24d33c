// `evodyn replay` for the leg and walker tasks: per start, trace_<k>.csv (one row per
// step: time, body position and velocity, stability, leg angles, foot states, neuron
// outputs), the forward velocity (Fig. 11), the first leg's neuron outputs (Fig. 12),
// the gait diagram (Fig. 13), and summary.json with each walk's gait analysis.
// A start given with --start is the legs' angle as a fraction of their range
// (-0.95: 95% of full backward, as in Figs. 11-12), one value or one per leg.

#include "evodyn/analysis/gait.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/base/rng.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/io/plot.hpp"
#include "evodyn/replay/replay.hpp"
#include "evodyn/replay/trace_table.hpp"
#include "evodyn/tasks/walker/task.hpp"
#include "walk_columns.hpp"

namespace evodyn {
namespace {

TraceTable walk_table(const WalkTrace& walk) {
  const GaitTrace& g = walk.gait;
  TraceTable table;
  table.add("time", g.time);
  table.add("body_x", g.body_x);
  table.add("body_velocity", g.body_velocity);
  table.add("stable", std::vector<double>(g.stable.begin(), g.stable.end()));
  add_leg_columns(table, g);
  for (std::size_t n = 0; n < walk.neuron_names.size(); ++n) table.add("out_" + walk.neuron_names[n], column_of(walk.outputs, n));
  for (std::size_t n = 0; n < walk.neuron_names.size(); ++n) table.add("state_" + walk.neuron_names[n], column_of(walk.states, n));
  for (std::size_t n = 0; n < walk.neuron_names.size(); ++n) table.add("input_" + walk.neuron_names[n], column_of(walk.inputs, n));
  return table;
}

std::string condition(const WalkTrace& walk) { return walk.sensors ? "with sensors" : "without sensors"; }

Figure velocity_figure(const WalkTrace& walk) {
  Figure f;
  f.title = "Forward velocity (" + condition(walk) + ")";
  f.xlabel = "time";
  f.ylabel = "velocity";
  f.series.push_back({"", walk.gait.time, walk.gait.body_velocity, "lines", "#1f77b4", 1.5});
  return f;
}

std::vector<Figure> neuron_panels(const WalkTrace& walk) {
  std::vector<Figure> panels;
  for (int n = 0; n < kLegNeurons; ++n) {
    Figure f;
    f.ylabel = walk.neuron_names[n];
    f.yrange = {{0.0, 1.0}};
    Series s{"", walk.gait.time, {}, "lines", "#1f77b4", 1.2};
    for (const auto& out : walk.outputs) s.y.push_back(out[n]);
    f.series.push_back(std::move(s));
    panels.push_back(std::move(f));
  }
  panels.front().title = walk.gait.legs.front() + " leg controller (" + condition(walk) + ")";
  panels.back().xlabel = "time";
  return panels;
}

}  // namespace

void replay_walker(const GenomeRecord& genome, const ReplayOptions& options) {
  const auto model = load_walker_model(genome.config);
  const int count = !options.starts.empty() ? static_cast<int>(options.starts.size())
                                            : std::max(1, options.random_starts);
  nlohmann::json walks = nlohmann::json::array();
  std::vector<WalkTrace> recordings;
  for (int k = 0; k < count; ++k) {
    throw_if_stop_requested();  // between whole files
    Rng rng(draw_seed(options.seed, static_cast<std::uint64_t>(k)));
    std::span<const double> fractions;
    if (!options.starts.empty()) fractions = options.starts[k];
    WalkTrace walk = trace_walk(*model, genome.parameters, rng, options.lesion_sensors, options.duration, fractions);
    const std::string name = "trace_" + std::to_string(k) + ".csv";
    const TraceTable table = walk_table(walk);
    write_file_atomically(options.out / name, table_csv_header(table) + table_csv_rows(table));
    const double duration = walk.gait.time.back();
    const GaitSummary gait = analyze_gait(walk.gait, GaitOptions{.transient = 0.25 * duration});
    walks.push_back({{"trace", name},
                     {"sensors", walk.sensors},
                     {"start_angles", walk.gait.leg_angle.front()},
                     {"distance", walk.distance},
                     {"duration", duration},
                     {"gait", gait_to_json(gait)}});
    recordings.push_back(std::move(walk));
  }
  if (!write_walk_summary(nlohmann::json::object(), genome, options, std::move(walks))) return;
  for (int k = 0; k < count; ++k) {
    throw_if_stop_requested();
    const WalkTrace& walk = recordings[k];
    const std::string suffix = "_" + std::to_string(k) + ".png";
    save_png(options.out / ("velocity" + suffix), velocity_figure(walk));
    save_png(options.out / ("neurons" + suffix), neuron_panels(walk), 900, 900);
    save_gait_diagram(walk.gait, options.out / ("gait" + suffix), "Gait (" + condition(walk) + ")");
  }
}

TraceTable play_walker_trial(const GenomeRecord& genome, const PlayOptions& options) {
  const auto model = load_walker_model(genome.config);
  Rng rng(draw_seed(options.seed, options.trial));
  return walk_table(trace_walk(*model, genome.parameters, rng, options.lesion_sensors, 0.0));
}

}  // namespace evodyn
