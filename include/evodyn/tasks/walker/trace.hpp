#pragma once
// A played walk, step by step: what the gait analysis, replays and figures read.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "evodyn/tasks/walker/task.hpp"

namespace evodyn {

struct GaitTrace {
  double dt = 0.1;                               // time between samples
  std::vector<std::string> legs;                 // labels in body order: L1, L2, L3, R1, R2, R3 ...
  std::vector<double> time;                      // one entry per sample
  std::vector<double> body_x;                    // forward position of the body
  std::vector<double> body_velocity;             // forward velocity
  std::vector<std::vector<std::uint8_t>> foot_down;  // [sample][leg]: 1 = stance
  std::vector<std::vector<double>> leg_angle;        // [sample][leg], radians, positive = forward
  // [sample]: 1 = statically stable (centre of mass over the support polygon).
  // Optional: left empty, the analysis reports no stability figures.
  std::vector<std::uint8_t> stable;
};

// One walk, sampled every step, for gait analysis, figures and replays.
struct WalkTrace {
  GaitTrace gait;                                 // stability included
  std::vector<std::string> neuron_names;          // "L1.foot", ...
  std::vector<std::vector<double>> inputs;        // [sample][neuron]: the weighted leg-angle reading it got
  std::vector<std::vector<double>> states;        // [sample][neuron]
  std::vector<std::vector<double>> outputs;       // [sample][neuron]
  bool sensors = true;
  double distance = 0.0;
};

// Plays a genome of a "leg" or "walker" model for `duration` (0: the model's) from a random
// start drawn from rng, or, when start_fractions is given, with the legs at those fractions of
// their range (-1 full backward, +1 full forward; one value for all legs or one per leg) and
// random neuron states. lesion removes the sensor.
WalkTrace trace_walk(const WalkerModel& model, std::span<const double> params, Rng& rng, bool lesion,
                     double duration, std::span<const double> start_fractions = {});

}  // namespace evodyn
