#pragma once
// What every legged walking task (planar "leg" and "walker", 3-D "walker3d") shares: the task.*
// keys of its trials and sensors, where a trial starts, the paper's error, and the mean of that
// error over the trials and sensor conditions.
#include <span>
#include <vector>

#include "evodyn/base/rng.hpp"
#include "evodyn/config/config.hpp"
#include "evodyn/genome/encoding.hpp"

namespace evodyn {

enum class SensorCondition { On, Off, Mixed };

// The shared task.* keys (their defaults live in the schema: declare_walk_keys).
struct WalkSettings {
  SensorCondition sensors{};
  int trials{};
  double duration{};
  double start_angle_fraction{};  // start angles uniform in this fraction of the hip range
  Interval state_range{};         // initial neuron states
  double angle_input_scale{};     // angle sensor reading per radian

  static WalkSettings from_config(const Config& config);
};

// task.sensors, task.trials, task.duration, task.start_angle_fraction, task.neuron_state_range,
// task.angle_input_scale.
void declare_walk_keys(Schema& schema);

// Where a trial starts: one hip angle per leg (radians) and one state per neuron.
struct WalkStart {
  std::vector<double> angles;
  std::vector<double> states;
};

// Leg angles uniform in the fraction of each hip range, then neuron states, in that order.
WalkStart draw_walk_start(Rng& rng, const WalkSettings& settings, std::span<const Interval> hip_ranges, int neurons);

// The paper's error of one trial: (distance at max_speed - distance travelled)^2.
inline double walk_error(double max_speed, double distance, double duration) {
  const double shortfall = max_speed * duration - distance;
  return shortfall * shortfall;
}

// The mean of trial_error(start, sensors) over the settings' trials: each trial draws a start
// (draw_start()) and is walked with the sensor, without it, or, mixed, both from that start.
template <class DrawStart, class TrialError>
double mean_walk_error(const WalkSettings& settings, DrawStart&& draw_start, TrialError&& trial_error) {
  double total = 0.0;
  int runs = 0;
  for (int trial = 0; trial < settings.trials; ++trial) {
    const WalkStart& start = draw_start();
    if (settings.sensors != SensorCondition::Off) {
      total += trial_error(start, true);
      ++runs;
    }
    if (settings.sensors != SensorCondition::On) {
      total += trial_error(start, false);
      ++runs;
    }
  }
  return total / runs;
}

// Which start a played trial walks and whether its sensor is on: trial k is start k, and under
// "mixed" trials 2k and 2k + 1 are start k with the sensor and without it, the order in which
// mean_walk_error walks them.
struct PlayedTrial {
  int start_index = 0;
  bool sensors = true;
};

inline PlayedTrial played_trial(SensorCondition condition, int trial) {
  if (condition == SensorCondition::Mixed) return {trial / 2, trial % 2 == 0};
  return {trial, condition == SensorCondition::On};
}

}  // namespace evodyn
