#include "evodyn/analysis/scripted_gait.hpp"

#include <cmath>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

bool in_first_tripod(const LegLayout& leg) { return (leg.segment + (leg.side == 'R' ? 1 : 0)) % 2 == 1; }

bool foot_down(const ScriptedGait& gait, const LegLayout& leg, double time) {
  double phase = std::fmod(time / gait.period, 1.0);
  if (gait.pattern == ScriptedPattern::Tripod && !in_first_tripod(leg)) phase = std::fmod(phase + 0.5, 1.0);
  return phase < gait.duty;
}

}  // namespace

ScriptedWalk walk_scripted_gait(const mjModel* model, const InsectLayout& layout, const ScriptedGait& gait,
                                double duration) {
  if (!(gait.period > 0.0) || !(gait.duty > 0.0 && gait.duty < 1.0))
    throw Error("scripted gait: the period must be positive and the duty inside (0, 1)");
  InsectBody body(model, layout, 0.0, gait.fallen_stance);
  const std::vector<double> upright(layout.legs.size(), 0.0);
  body.reset(upright);
  const long steps = std::lround(duration / body.dt());
  const double start = body.body_x();
  long stable_steps = 0;
  bool was_stable = true;
  ScriptedWalk walk;
  for (long s = 0; s < steps; ++s) {
    const double time = static_cast<double>(s) * body.dt();
    for (int i = 0; i < body.leg_count(); ++i) {
      const bool down = foot_down(gait, layout.legs[i], time);
      body.set_foot(i, down);
      body.set_command(i, down ? gait.stance_command : gait.swing_command);
    }
    body.step();
    const bool stable = body.walked_supported();
    if (stable) ++stable_steps;
    if (was_stable && !stable) ++walk.falls;
    was_stable = stable;
  }
  walk.distance = body.body_x() - start;
  walk.speed = walk.distance / duration;
  walk.stable_fraction = steps > 0 ? static_cast<double>(stable_steps) / static_cast<double>(steps) : 0.0;
  return walk;
}

ScriptedSearch best_scripted_gait(const mjModel* model, const InsectLayout& layout, const ScriptedGait& base,
                                  double duration, std::span<const double> periods, std::span<const double> duties) {
  ScriptedSearch best;
  for (const double period : periods) {
    for (const double duty : duties) {
      ScriptedGait gait = base;
      gait.period = period;
      gait.duty = duty;
      const ScriptedWalk walk = walk_scripted_gait(model, layout, gait, duration);
      if (best.walks++ == 0 || walk.distance > best.walk.distance) {
        best.gait = gait;
        best.walk = walk;
      }
    }
  }
  return best;
}

ScriptedPattern parse_scripted_pattern(const std::string& word) {
  if (word == "tripod") return ScriptedPattern::Tripod;
  if (word == "pronk") return ScriptedPattern::Pronk;
  throw Error("scripted gait: '" + word + "' is not a pattern (tripod or pronk)");
}

const char* pattern_name(ScriptedPattern pattern) { return pattern == ScriptedPattern::Tripod ? "tripod" : "pronk"; }

nlohmann::json scripted_to_json(const ScriptedGait& gait, const ScriptedWalk& walk) {
  return {{"pattern", pattern_name(gait.pattern)},
          {"period", gait.period},
          {"duty", gait.duty},
          {"stance_command", gait.stance_command},
          {"swing_command", gait.swing_command},
          {"fallen_stance", fallen_stance_name(gait.fallen_stance)},
          {"distance", walk.distance},
          {"speed", walk.speed},
          {"stable_fraction", walk.stable_fraction},
          {"falls", walk.falls}};
}

}  // namespace evodyn
