#pragma once
// The locomotion tasks of section 5: "leg" (one leg, 40 parameters) and "walker"
// (a leg controller on every leg plus couplings: 50 parameters, or 10 when a fixed
// evolved leg controller is given). Error = mean over trials of
// (distance at the body's maximum speed - distance travelled)^2, from random leg
// angles and neuron states; the sensor condition decides whether the leg-angle
// input is on, forced to zero (central pattern generator), or both (mixed).
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "evodyn/analysis/gait.hpp"
#include "evodyn/ctrnn.hpp"
#include "evodyn/task.hpp"
#include "evodyn/tasks/walker_body.hpp"
#include "evodyn/tasks/walker_controller.hpp"

namespace evodyn {

enum class SensorCondition { On, Off, Mixed };

struct WalkerSettings {
  std::string model;
  SensorCondition sensors = SensorCondition::On;
  int trials = 1;
  double duration = 220.0;
  double timestep = 0.0;              // 0: the model's
  double start_angle_fraction = 1.0;  // start angles uniform in this fraction of the hip range
  Interval state_range{-1.0, 1.0};    // initial neuron states
  std::string leg_controller;         // walker only: fixed evolved leg controller (best.json)

  static WalkerSettings from_config(const Config& config);
};

// Where a trial starts: one hip angle per leg (radians) and one state per neuron.
struct WalkStart {
  std::vector<double> angles;
  std::vector<double> states;
};

class WalkerTask final : public Task {
 public:
  // coupled: the "walker" architecture (couplings between legs); else the "leg" one.
  WalkerTask(const Config& config, bool coupled);

  const std::vector<ParamSpec>& parameters() const override { return specs_; }
  double evaluate(std::span<const double> params, Rng& rng) override;
  double worst_fitness() const override;
  std::string fingerprint() const override;  // the body and any fixed leg controller
  // Trial numbering: start k with sensors as evolved; under "mixed", 2k with and 2k+1 without.
  void play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer) override;

  const WalkerSettings& settings() const { return settings_; }
  InsectBody& body() { return body_; }
  const Ctrnn& network() const { return net_; }
  double max_speed() const { return max_speed_; }

  // Builds the network from a genome's parameters.
  void configure(std::span<const double> params);
  WalkStart draw_start(Rng& rng) const;
  // Runs one trial of the configured network; on_step() is called after the start and
  // after every step. Returns the forward distance travelled.
  template <class OnStep>
  double run(const WalkStart& start, bool sensors, double duration, OnStep&& on_step);
  double run(const WalkStart& start, bool sensors, double duration) {
    return run(start, sensors, duration, [] {});
  }

 private:
  double error_of(double distance, double duration) const;

  WalkerSettings settings_;
  bool coupled_;
  std::vector<ParamSpec> specs_;
  std::vector<double> fixed_leg_params_;  // modular: the evolved leg controller
  std::vector<double> leg_params_;
  ModelPtr model_;
  InsectBody body_;
  Ctrnn net_;
  LocomotionDriver driver_;
  double max_speed_ = 6.0;
  WalkStart start_;
};

template <class OnStep>
double WalkerTask::run(const WalkStart& start, bool sensors, double duration, OnStep&& on_step) {
  body_.reset(start.angles);
  for (int i = 0; i < net_.size(); ++i) net_.set_state(i, start.states[i]);
  driver_.set_sensors(sensors);
  driver_.apply_outputs();
  const double x0 = body_.body_x();
  on_step();
  const long steps = std::lround(duration / body_.dt());
  for (long k = 0; k < steps; ++k) {
    driver_.step();
    on_step();
  }
  return body_.body_x() - x0;
}

// One walk, sampled every step, for gait analysis and figures.
struct WalkRecording {
  GaitTrace gait;                                 // stability included
  std::vector<std::string> neuron_names;          // "L1.foot", ...
  std::vector<std::vector<double>> outputs;       // [sample][neuron]
  bool sensors = true;
  double distance = 0.0;
};

// Plays a genome of a "leg" or "walker" config for `duration` (0: the config's) from a
// random start drawn from rng, or, when start_fractions is given, with the legs at those
// fractions of their range (-1 full backward, +1 full forward; one value for all legs or
// one per leg) and random neuron states. lesion removes the sensor.
WalkRecording record_walk(const Config& config, std::span<const double> params, Rng& rng, bool lesion,
                          double duration, std::span<const double> start_fractions = {});

}  // namespace evodyn
