// `evodyn replay` for chemotaxis: trajectory.csv (one row per step, a trial column),
// summary.json, and figures: trajectories.png (Fig. 1: arena, patch, paths, start markers)
// and neurons.png (every neuron's output over the first trial).
#include <cmath>
#include <numbers>
#include <sstream>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/io/plot.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/replay/replay.hpp"
#include "evodyn/replay/trace_table.hpp"
#include "evodyn/tasks/chemotaxis/trace.hpp"

namespace evodyn {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

TraceTable trial_table(const ChemotaxisLayout& layout, std::size_t trial, const ChemotaxisTrace& t) {
  TraceTable table;
  table.add("trial", std::vector<double>(t.time.size(), static_cast<double>(trial)));
  table.add("time", t.time);
  table.add("x", t.x);
  table.add("y", t.y);
  table.add("heading", t.heading);
  table.add("distance", t.distance);
  for (std::size_t k = 0; k < layout.sensor_sites.size(); ++k)
    table.add("intensity_" + layout.sensor_sites[k], column_of(t.intensity, k));
  for (std::size_t n = 0; n < layout.neuron_names.size(); ++n) table.add("state_" + layout.neuron_names[n], column_of(t.state, n));
  for (std::size_t n = 0; n < layout.neuron_names.size(); ++n)
    table.add("output_" + layout.neuron_names[n], column_of(t.output, n));
  return table;
}

// A lesioned agent smells nothing.
Config played_config(const GenomeRecord& genome, bool lesion_sensors) {
  Config config = genome.config;
  if (lesion_sensors) config.set("task.sensor_gain", 0.0);
  return config;
}

Figure trajectory_figure(const ChemotaxisArena& arena, const std::vector<ChemotaxisStart>& starts,
                         const std::vector<ChemotaxisTrace>& traces, const std::string& title) {
  Figure f;
  f.title = title;
  f.xlabel = "x (px)";
  f.ylabel = "y (px)";
  f.width = f.height = 800;
  f.equal_axes = true;
  const double h = arena.half_width, margin = 0.03 * h;
  f.xrange = {{-h - margin, h + margin}};
  f.yrange = {{-h - margin, h + margin}};
  f.series.push_back({"", {-h, h, h, -h, -h}, {-h, -h, h, h, -h}, "lines", "#555555", 2.0});
  f.circles.push_back({arena.patch_x, arena.patch_y, arena.patch_radius, "#2ca02c", true});
  for (const auto& t : traces) f.series.push_back({"", t.x, t.y, "lines", "#1f3f9f", 1.0});
  Series marks{"start", {}, {}, "points", "#d62728", 1.5};
  for (const auto& s : starts) {
    marks.x.push_back(s.x);
    marks.y.push_back(s.y);
  }
  f.series.push_back(marks);
  return f;
}

std::vector<Figure> neuron_panels(const ChemotaxisLayout& layout, const ChemotaxisTrace& t) {
  std::vector<Figure> panels;
  for (std::size_t n = 0; n < layout.neuron_names.size(); ++n) {
    Figure f;
    f.ylabel = layout.neuron_names[n];
    f.yrange = {{0.0, 1.0}};
    Series s{"", t.time, {}, "lines", "#1f77b4", 1.2};
    for (const auto& o : t.output) s.y.push_back(o[n]);
    f.series.push_back(std::move(s));
    panels.push_back(std::move(f));
  }
  panels.back().xlabel = "time";
  return panels;
}

}  // namespace

void replay_chemotaxis(const GenomeRecord& genome, const ReplayOptions& options) {
  const Config config = played_config(genome, options.lesion_sensors);
  const ChemotaxisModel model(config);
  ChemotaxisEpisode episode(model);
  episode.agent().set_parameters(genome.parameters);
  const int steps = options.duration > 0 ? model.steps_for(options.duration) : model.steps();
  const auto starts = play_starts(model, options.starts, options.random_starts, options.seed);
  const double radius = config.get_double("task.success_radius");

  std::string csv;
  std::vector<ChemotaxisTrace> traces;
  nlohmann::json trials = nlohmann::json::array();
  double squared = 0.0;
  int within = 0;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    throw_if_stop_requested();  // nothing is written until every trial has been played
    Rng rng = play_rng(options.seed, k);
    traces.push_back(trace_chemotaxis_trial(episode, starts[k], rng, steps));
    const double d = traces.back().distance.back();
    const TraceTable table = trial_table(model.layout(), k, traces.back());
    if (k == 0) csv += table_csv_header(table);
    csv += table_csv_rows(table);
    trials.push_back({{"start", {starts[k].x, starts[k].y, starts[k].heading / kDegree}},
                      {"final_distance", d},
                      {"within_radius", d <= radius}});
    squared += d * d;
    within += d <= radius;
  }
  const double n = static_cast<double>(starts.size());
  nlohmann::json summary;
  summary["trials"] = trials;
  summary["duration"] = steps * model.dt();
  summary["success_radius"] = radius;
  summary["success_fraction"] = within / n;
  summary["mean_squared_distance"] = squared / n;
  summary["heading_unit"] = "degrees";
  write_file_atomically(options.out / "trajectory.csv", csv);
  write_file_atomically(options.out / "summary.json", summary.dump(2) + "\n");
  if (!gnuplot_available()) {
    if (options.warn) options.warn("gnuplot not found, figures skipped");
    return;
  }
  throw_if_stop_requested();
  std::ostringstream title;
  title << "Chemotaxis: " << starts.size() << " starts, " << within << " end within " << radius << " px";
  save_png(options.out / "trajectories.png", trajectory_figure(model.arena(), starts, traces, title.str()));
  save_png(options.out / "neurons.png", neuron_panels(model.layout(), traces.front()), 900, 900);
}

TraceTable play_chemotaxis_trial(const GenomeRecord& genome, const PlayOptions& options) {
  const ChemotaxisModel model(played_config(genome, options.lesion_sensors));
  ChemotaxisEpisode episode(model);
  episode.agent().set_parameters(genome.parameters);
  const auto starts = play_starts(model, {}, 0, options.seed);
  if (options.trial >= starts.size())
    throw Error("trial " + std::to_string(options.trial) + ": the task has " + std::to_string(starts.size()) +
                " starts (0 to " + std::to_string(starts.size() - 1) + ")");
  Rng rng = play_rng(options.seed, options.trial);
  return trial_table(model.layout(), options.trial,
                     trace_chemotaxis_trial(episode, starts[options.trial], rng, model.steps()));
}

}  // namespace evodyn
