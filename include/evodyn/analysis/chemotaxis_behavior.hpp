#pragma once
// Analyses of evolved chemotaxis controllers (section 3.2).
//
// Behaviour, per trial, from a run of twice the task's duration T:
//  - success: the agent ends within the success radius of the patch centre at T;
//    remains: it is also within it at 2T (a fixed-time distance rewards agents that merely
//    pass the patch at T).
//  - near-patch class, from the path after the first arrival within the success radius:
//      stop          mean path speed below stop_speed;
//      orbit         the path circles the patch centre: its own centre lies within half the
//                    mean patch distance of the patch and the distance varies little
//                    (coefficient of variation below orbit_cv);
//      small circle  a loop whose radius of gyration about its own centre is at most
//                    small_circle_radius (not centred on the patch);
//      patrol        at least two crossings into the patch disc (patch_radius);
//      irregular     none of these.
//  - approach strategy, from the path before arrival, split at far_distance from the patch:
//    turn reversals (sign changes of the turn rate beyond +-reversal_turn_rate, hysteresis)
//    per time unit, and the bias: mean(turn rate * sign(bearing of the patch)) / mean(|turn
//    rate|), +1 when every turn goes toward the patch. klinotaxis: at least
//    klinotaxis_reversal_rate reversals per time unit and a positive bias (side-to-side
//    oscillation biased toward the patch); tropotaxis: fewer reversals and a positive bias
//    (steady turning toward the stronger side); other: no bias toward the patch.
//
// Clamp: the sensory inputs are held fixed, the network runs for a transient, then a window
// decides: settled (every motor output's range below tolerance), oscillating (the motor
// output crosses its mid-level upward at least three times; the period is the mean interval)
// or unsettled.
#include <span>
#include <string>
#include <vector>

#include "evodyn/tasks/chemotaxis/trace.hpp"

namespace evodyn {

struct BehaviorCriteria {
  double success_radius = 20.0;
  double stop_speed = 0.2;              // px per time unit (2% of top speed)
  double orbit_cv = 0.25;
  double small_circle_radius = 15.0;    // px
  double far_distance = 80.0;           // px
  double reversal_turn_rate = 0.4;      // rad per time unit (10% of the top turn rate)
  double klinotaxis_reversal_rate = 0.2;  // reversals per time unit
};

// The criteria a user may set by name (`evodyn analyze behavior --criterion NAME=VALUE`): every
// field but success_radius, which is the task's own (task.success_radius).
std::vector<std::string> behavior_criterion_names();
double behavior_criterion(const BehaviorCriteria& criteria, const std::string& name);
// Throws Error naming the criterion when the name is unknown or the value is not positive.
void set_behavior_criterion(BehaviorCriteria& criteria, const std::string& name, double value);

struct NearPatchBehavior {
  bool arrived = false;
  double arrival_time = 0.0;
  double mean_speed = 0.0, gyration_radius = 0.0, mean_distance = 0.0, distance_cv = 0.0;
  int crossings = 0;
  std::string label = "never arrived";
};

struct ApproachBehavior {
  double duration = 0.0;        // time units the segment lasted
  double reversal_rate = 0.0;   // per time unit
  double bias = 0.0;
  std::string label = "none";   // none when the segment is empty
};

struct TrialBehavior {
  ChemotaxisStart start;
  double distance_at_duration = 0.0, distance_at_twice = 0.0;
  bool success = false, remains = false;
  NearPatchBehavior near_patch;
  ApproachBehavior far, near;
};

NearPatchBehavior classify_near_patch(const ChemotaxisTrace& trace, const ChemotaxisArena& arena,
                                      const BehaviorCriteria& criteria);
// The approach over the steps [begin, end) of the trace.
ApproachBehavior classify_approach(const ChemotaxisTrace& trace, const ChemotaxisArena& arena, std::size_t begin,
                                   std::size_t end, const BehaviorCriteria& criteria);
TrialBehavior analyze_chemotaxis_trial(ChemotaxisEpisode& episode, const ChemotaxisStart& start, Rng& rng,
                                       const BehaviorCriteria& criteria);

struct ClampOptions {
  double transient = 300.0;  // time units discarded
  double window = 300.0;     // time units examined
  double tolerance = 1e-3;   // output range below which a motor has settled
};

struct MotorLevel {
  double mean = 0.0, min = 0.0, max = 0.0;
  double active_fraction = 0.0;  // share of the window with output above 0.5
};

struct ClampResult {
  std::string mode;     // settled, oscillating or unsettled
  double period = 0.0;  // time units, when oscillating
  MotorLevel left, right;
};

// Runs `network` (a copy) with each sensory neuron's input held at `inputs` from the given
// initial states, with step dt.
ClampResult clamp_network(Ctrnn network, std::span<const int> sensor_neurons, std::span<const double> inputs,
                          int motor_left, int motor_right, std::span<const double> initial_states, double dt,
                          const ClampOptions& options);

}  // namespace evodyn
