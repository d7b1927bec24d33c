#pragma once
// Fixed open-loop stepping patterns walked on an insect body, with no controller: what a body
// allows a tripod and a pronk (every leg at once) to reach. A baseline for evolved gaits, and a
// way to see what a change of body (masses, decay, ranges) does to each gait.
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "evodyn/tasks/walker/body.hpp"

namespace evodyn {

enum class ScriptedPattern { Tripod, Pronk };

// Legs are driven in cycles of `period` time units. Tripod: L1, R2, L3 (and every leg whose
// segment number plus side is odd, R counting 1) are down for the first `duty` of each cycle, the
// other tripod half a cycle later. Pronk: every foot is down for the first `duty` of each cycle.
// A down leg's hip command is `stance_command` (negative pushes the body forward), an up leg's
// `swing_command`. The body walks under `fallen_stance` (task.fallen_stance's rule).
struct ScriptedGait {
  ScriptedPattern pattern = ScriptedPattern::Tripod;
  double period = 6.0;
  double duty = 0.5;
  double stance_command = -1.0;
  double swing_command = 1.0;
  FallenStance fallen_stance = FallenStance::Hold;
};

struct ScriptedWalk {
  double distance = 0.0;         // forward travel of the body
  double speed = 0.0;            // distance / duration
  double stable_fraction = 0.0;  // of the steps
  int falls = 0;                 // stable -> unstable transitions
};

// Walks `duration` time units from rest with every leg at angle 0 and every foot up.
ScriptedWalk walk_scripted_gait(const mjModel* model, const InsectLayout& layout, const ScriptedGait& gait,
                                double duration);

struct ScriptedSearch {
  ScriptedGait gait;  // the farthest-walking period and duty of the grid
  ScriptedWalk walk;
  int walks = 0;      // grid points tried
};

// Tries every period x duty of the grids (other fields from `base`); ties keep the first.
ScriptedSearch best_scripted_gait(const mjModel* model, const InsectLayout& layout, const ScriptedGait& base,
                                  double duration, std::span<const double> periods, std::span<const double> duties);

ScriptedPattern parse_scripted_pattern(const std::string& word);  // "tripod" or "pronk"; Error otherwise
const char* pattern_name(ScriptedPattern pattern);
nlohmann::json scripted_to_json(const ScriptedGait& gait, const ScriptedWalk& walk);

}  // namespace evodyn
