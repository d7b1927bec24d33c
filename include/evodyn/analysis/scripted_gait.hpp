#pragma once
// Fixed open-loop stepping patterns walked on an insect body, with no controller: what a body
// allows a tripod and a pronk (every leg at once) to reach. A baseline for evolved gaits, and a
// way to see what a change of body (masses, decay, ranges, the 3-D insect's physics) does to
// each gait.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "evodyn/config/config.hpp"
#include "evodyn/tasks/walker/body.hpp"
#include "evodyn/tasks/walker3d/task.hpp"

namespace evodyn {

enum class ScriptedPattern { Tripod, Pronk };

// Legs are driven in cycles of `period` time units. Tripod: L1, R2, L3 (and every leg whose
// segment number plus side is odd, R counting 1) are down for the first `duty` of each cycle, the
// other tripod half a cycle later. Pronk: every foot is down for the first `duty` of each cycle.
// A down leg's hip command is `stance_command` (negative pushes the body forward), an up leg's
// `swing_command`. The planar body walks under `fallen_stance` (task.fallen_stance's rule); the
// 3-D insect has no such rule.
struct ScriptedGait {
  ScriptedPattern pattern = ScriptedPattern::Tripod;
  double period = 6.0;
  double duty = 0.5;
  double stance_command = -1.0;
  double swing_command = 1.0;
  FallenStance fallen_stance = FallenStance::Hold;
};

// Whether the gait holds this leg's foot down at `time` (throws Error on a bad period or duty).
bool scripted_foot_down(const ScriptedGait& gait, char side, int segment, double time);

struct ScriptedWalk {
  double distance = 0.0;         // forward travel of the body (3-D: along its start heading)
  double speed = 0.0;            // distance / duration
  double stable_fraction = 0.0;  // planar: of the steps statically stable; 3-D: of the time off the belly
  int falls = 0;                 // planar: stable -> unstable transitions; 3-D: the belly coming down
  bool diverged = false;         // the simulation blew up: the walk is never the best of a search
  std::optional<Walk3dRecord> physical;  // the 3-D insect's record (slip, roll, pitch, heading drift)
};

// The planar insect: walks `duration` time units from rest with every leg at angle 0 and every
// foot up, at `timestep` (0: the model's).
ScriptedWalk walk_scripted_gait(const mjModel* model, const InsectLayout& layout, const ScriptedGait& gait,
                                double duration, double timestep = 0.0);
// Sets each foot and hip command of the 3-D insect as the gait has them at the body's clock (the
// caller then steps it).
void command_scripted_gait(Insect3dBody& body, const ScriptedGait& gait);
// The 3-D insect as `model`'s settings make it (gravity, timestep, control step, double stance):
// every hip at 0, standing for the settings' settle time, then `duration` time units.
ScriptedWalk walk_scripted_gait(const Walker3dModel& model, const ScriptedGait& gait, double duration);

struct ScriptedSearch {
  ScriptedGait gait;  // the farthest-walking period and duty of the grid
  ScriptedWalk walk;
  int walks = 0;      // grid points tried
  int diverged = 0;   // of them, walks whose simulation blew up
};

// Tries every period x duty of the grids (other fields from `base`) with `walk`, on `threads`
// threads (<= 0: one per core; `walk` is then called from several at once); ties keep the first
// grid point, so the result does not depend on the thread count.
using ScriptedWalker = std::function<ScriptedWalk(const ScriptedGait&)>;
ScriptedSearch best_scripted_gait(const ScriptedWalker& walk, const ScriptedGait& base, std::span<const double> periods,
                                  std::span<const double> duties, int threads = 1);

// A search on the insect an experiment config names: task walker (its task.model, task.timestep
// and task.fallen_stance) or walker3d (its body, gravity, timestep and double stance).
struct ScriptedRequest {
  ScriptedGait base;                   // pattern and commands; the planar fallen stance is the config's
  double duration = 220.0;
  std::optional<double> period, duty;  // unset: the grids 1, 1.5, ... 30 and 0.05, 0.1, ... 0.95
  int threads = 0;                     // <= 0: one per core
};
// Throws Error for a config of another task, and when every walk diverged.
ScriptedSearch search_scripted_gait(const Config& config, const ScriptedRequest& request);
// What `evodyn analyze scripted --json` prints for a search.
nlohmann::json scripted_report(const Config& config, const ScriptedSearch& best, double duration);

ScriptedPattern parse_scripted_pattern(const std::string& word);  // "tripod" or "pronk"; Error otherwise
const char* pattern_name(ScriptedPattern pattern);
// `duration`: the walk's, for the 3-D record's speed.
nlohmann::json scripted_to_json(const ScriptedGait& gait, const ScriptedWalk& walk, double duration);

}  // namespace evodyn
