#include "evodyn/analysis/scripted_gait.hpp"

#include <cmath>

#include "evodyn/base/error.hpp"
#include "evodyn/base/parallel_for.hpp"
#include "evodyn/sim/divergence.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/tasks/walker3d/record_json.hpp"

namespace evodyn {
namespace {

bool in_first_tripod(char side, int segment) { return (segment + (side == 'R' ? 1 : 0)) % 2 == 1; }

void check_gait(const ScriptedGait& gait) {
  if (!(gait.period > 0.0) || !(gait.duty > 0.0 && gait.duty < 1.0))
    throw Error("scripted gait: the period must be positive and the duty inside (0, 1)");
}

}  // namespace

bool scripted_foot_down(const ScriptedGait& gait, char side, int segment, double time) {
  check_gait(gait);
  double phase = std::fmod(time / gait.period, 1.0);
  if (gait.pattern == ScriptedPattern::Tripod && !in_first_tripod(side, segment)) phase = std::fmod(phase + 0.5, 1.0);
  return phase < gait.duty;
}

ScriptedWalk walk_scripted_gait(const mjModel* model, const InsectLayout& layout, const ScriptedGait& gait,
                                double duration, double timestep) {
  check_gait(gait);
  InsectBody body(model, layout, timestep, gait.fallen_stance);
  const std::vector<double> upright(layout.legs.size(), 0.0);
  body.reset(upright);
  const long steps = std::lround(duration / body.dt());
  const double start = body.body_x();
  long stable_steps = 0;
  bool was_stable = true;
  ScriptedWalk walk;
  try {
    for (long s = 0; s < steps; ++s) {
      const double time = static_cast<double>(s) * body.dt();
      for (int i = 0; i < body.leg_count(); ++i) {
        const bool down = scripted_foot_down(gait, layout.legs[i].side, layout.legs[i].segment, time);
        body.set_foot(i, down);
        body.set_command(i, down ? gait.stance_command : gait.swing_command);
      }
      body.step();
      const bool stable = body.walked_supported();
      if (stable) ++stable_steps;
      if (was_stable && !stable) ++walk.falls;
      was_stable = stable;
    }
  } catch (const SimulationDiverged&) {
    walk.diverged = true;
  }
  walk.distance = body.body_x() - start;
  walk.speed = walk.distance / duration;
  walk.stable_fraction = steps > 0 ? static_cast<double>(stable_steps) / static_cast<double>(steps) : 0.0;
  return walk;
}

void command_scripted_gait(Insect3dBody& body, const ScriptedGait& gait) {
  for (int i = 0; i < body.leg_count(); ++i) {
    const LegLabel& leg = body.layout().legs[i].name;
    const bool down = scripted_foot_down(gait, leg.side, leg.segment, body.time());
    body.set_foot(i, down);
    body.set_command(i, down ? gait.stance_command : gait.swing_command);
  }
}

ScriptedWalk walk_scripted_gait(const Walker3dModel& model, const ScriptedGait& gait, double duration) {
  check_gait(gait);
  const Walker3dSettings& settings = model.settings();
  Insect3dBody body(model.body_model(), model.layout(), settings.control_step, settings.min_double_stance);
  const std::vector<double> upright(model.layout().legs.size(), 0.0);
  body.reset(upright, settings.settle);
  const long steps = std::lround(duration / body.dt());
  ScriptedWalk walk;
  try {
    for (long s = 0; s < steps; ++s) {
      command_scripted_gait(body, gait);
      body.step();
    }
  } catch (const SimulationDiverged&) {
    walk.diverged = true;
  }
  const Walk3dRecord& record = body.record();
  walk.distance = record.distance;
  walk.speed = walk.distance / duration;
  walk.falls = record.falls;
  walk.stable_fraction = duration > 0.0 ? 1.0 - record.fallen_time / duration : 0.0;
  walk.physical = record;
  return walk;
}

ScriptedSearch best_scripted_gait(const ScriptedWalker& walk, const ScriptedGait& base, std::span<const double> periods,
                                  std::span<const double> duties, int threads) {
  std::vector<ScriptedGait> grid;
  for (const double period : periods)
    for (const double duty : duties) {
      ScriptedGait gait = base;
      gait.period = period;
      gait.duty = duty;
      grid.push_back(gait);
    }
  std::vector<ScriptedWalk> walks(grid.size());
  parallel_for(grid.size(), threads, [&](std::size_t i) { walks[i] = walk(grid[i]); });
  ScriptedSearch best;
  best.walks = static_cast<int>(grid.size());
  bool found = false;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (walks[i].diverged) {
      ++best.diverged;
      continue;
    }
    if (!found || walks[i].distance > best.walk.distance) {
      best.gait = grid[i];
      best.walk = walks[i];
      found = true;
    }
  }
  return best;
}

namespace {

std::vector<double> grid(double lo, double hi, double step) {
  std::vector<double> values;
  // Rounded so that the printed grid points read 0.7, not 0.7000000000000001.
  for (int k = 0; lo + k * step <= hi + 1e-9; ++k) values.push_back(std::round((lo + k * step) * 1e6) / 1e6);
  return values;
}

}  // namespace

ScriptedSearch search_scripted_gait(const Config& config, const ScriptedRequest& request) {
  const std::string& kind = config.task_name();
  if (kind != "walker" && kind != "walker3d")
    throw Error(config.source() + ": analyze scripted walks an insect (task walker or walker3d), not task " + kind);
  const std::vector<double> periods = request.period ? std::vector<double>{*request.period} : grid(1.0, 30.0, 0.5);
  const std::vector<double> duties = request.duty ? std::vector<double>{*request.duty} : grid(0.05, 0.95, 0.05);
  const double duration = request.duration;
  ScriptedSearch best;
  if (kind == "walker3d") {
    const auto model = load_walker3d_model(config);
    best = best_scripted_gait([&](const ScriptedGait& g) { return walk_scripted_gait(*model, g, duration); },
                              request.base, periods, duties, request.threads);
  } else {
    ScriptedGait base = request.base;
    base.fallen_stance = parse_fallen_stance(config.get_string("task.fallen_stance"));
    const std::string& path = config.get_string("task.model");
    const auto model = shared_model(path);
    const InsectLayout layout = InsectLayout::from_model(model.get(), path);
    const double timestep = config.get_double("task.timestep");
    best = best_scripted_gait(
        [&](const ScriptedGait& g) { return walk_scripted_gait(model.get(), layout, g, duration, timestep); }, base,
        periods, duties, request.threads);
  }
  if (best.diverged == best.walks)
    throw Error("analyze scripted: every walk's simulation diverged (" + std::to_string(best.walks) + " of them)");
  return best;
}

nlohmann::json scripted_report(const Config& config, const ScriptedSearch& best, double duration) {
  nlohmann::json j = scripted_to_json(best.gait, best.walk, duration);
  j["task"] = config.task_name();
  j["model"] = config.get_string("task.model");
  j["duration"] = duration;
  j["grid_points"] = best.walks;
  j["diverged_walks"] = best.diverged;
  return j;
}

ScriptedPattern parse_scripted_pattern(const std::string& word) {
  if (word == "tripod") return ScriptedPattern::Tripod;
  if (word == "pronk") return ScriptedPattern::Pronk;
  throw Error("scripted gait: '" + word + "' is not a pattern (tripod or pronk)");
}

const char* pattern_name(ScriptedPattern pattern) { return pattern == ScriptedPattern::Tripod ? "tripod" : "pronk"; }

nlohmann::json scripted_to_json(const ScriptedGait& gait, const ScriptedWalk& walk, double duration) {
  nlohmann::json j = {{"pattern", pattern_name(gait.pattern)},
                      {"period", gait.period},
                      {"duty", gait.duty},
                      {"stance_command", gait.stance_command},
                      {"swing_command", gait.swing_command},
                      {"distance", walk.distance},
                      {"speed", walk.speed},
                      {"stable_fraction", walk.stable_fraction},
                      {"falls", walk.falls},
                      {"diverged", walk.diverged}};
  if (walk.physical)
    j["physical"] = record_json(*walk.physical, duration);
  else
    j["fallen_stance"] = fallen_stance_name(gait.fallen_stance);
  return j;
}

}  // namespace evodyn
