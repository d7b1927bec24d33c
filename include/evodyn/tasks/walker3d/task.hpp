#pragma once
// "walker3d": the hexapod task of section 5.3 on the physical 3-D insect (walker3d/body.hpp).
// The controller is the planar walker's, unchanged (50 parameters: a leg controller copied to
// every leg plus couplings), so a planar "walker" genome walks this body as it is. Error = mean
// over trials of (max speed x duration - distance along the start heading)^2. No stability rule:
// the body stands or falls by physics; each walk's falls, slip, roll, pitch and heading drift are
// recorded (Walker3dEpisode::records()).
#include <span>
#include <string>
#include <vector>

#include "evodyn/ctrnn/ctrnn.hpp"
#include "evodyn/eval/task.hpp"
#include "evodyn/tasks/walker/controller.hpp"
#include "evodyn/tasks/walker/walk_settings.hpp"
#include "evodyn/tasks/walker3d/body.hpp"

namespace evodyn {

struct Walker3dSettings : WalkSettings {
  std::string model;
  double gravity{};            // downward, length per time unit squared
  double timestep{};           // MuJoCo's step; 0: the model's
  double control_step{};       // one network step and one set of commands
  double min_double_stance{};  // the switch rule (Insect3dBody)
  double settle{};             // standing on every foot before a trial's clock starts

  static Walker3dSettings from_config(const Config& config);
};

class Walker3dModel final : public TaskModel {
 public:
  explicit Walker3dModel(const Config& config);

  const std::vector<ParamSpec>& parameters() const override { return specs_; }
  double worst_error() const override;
  std::string fingerprint() const override;
  std::unique_ptr<Episode> start_episode() const override;

  const Walker3dSettings& settings() const { return settings_; }
  // The compiled body with the settings' gravity and timestep: shared, never written.
  const mjModel* body_model() const { return model_.get(); }
  const Insect3dLayout& layout() const { return layout_; }
  int neurons() const { return kLegNeurons * static_cast<int>(layout_.legs.size()); }
  WalkStart draw_start(Rng& rng) const;
  double error_of(double distance) const { return walk_error(layout_.max_speed, distance, settings_.duration); }

 private:
  Walker3dSettings settings_;
  std::vector<ParamSpec> specs_;
  SharedModel model_;
  Insect3dLayout layout_;
};

class Walker3dEpisode final : public Episode {
 public:
  explicit Walker3dEpisode(const Walker3dModel& model);

  double evaluate(std::span<const double> params, Rng& rng) override;
  // Trial numbering as the planar walker's: start k; under "mixed", 2k with and 2k+1 without.
  void play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer) override;

  // Builds the network from a genome's 50 parameters.
  void configure(std::span<const double> params);
  // One walk of the configured network from `start`; on_step() after the start and every step.
  template <class OnStep>
  Walk3dRecord run(const WalkStart& start, bool sensors, double duration, OnStep&& on_step);
  Walk3dRecord run(const WalkStart& start, bool sensors, double duration) {
    return run(start, sensors, duration, [] {});
  }
  // The walks of the last evaluate(), in order.
  const std::vector<Walk3dRecord>& records() const { return records_; }
  Insect3dBody& body() { return body_; }

 private:
  const Walker3dModel& model_;
  std::vector<double> leg_params_;
  Insect3dBody body_;
  Ctrnn net_;
  LocomotionDriver<Insect3dBody> driver_;
  WalkStart start_;
  std::vector<Walk3dRecord> records_;
};

template <class OnStep>
Walk3dRecord Walker3dEpisode::run(const WalkStart& start, bool sensors, double duration, OnStep&& on_step) {
  body_.reset(start.angles, model_.settings().settle);
  for (int i = 0; i < net_.size(); ++i) net_.set_state(i, start.states[i]);
  driver_.set_sensors(sensors);
  driver_.apply_outputs();
  on_step();
  const long steps = std::lround(duration / body_.dt());
  for (long k = 0; k < steps; ++k) {
    driver_.step();
    on_step();
  }
  return body_.record();
}

TaskKind walker3d_task_kind();
// The model of a "walker3d" experiment.
std::shared_ptr<const Walker3dModel> load_walker3d_model(const Config& config);

}  // namespace evodyn
