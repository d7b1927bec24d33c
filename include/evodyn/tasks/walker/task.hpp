#pragma once
// The locomotion tasks of section 5: "leg" (one leg, 40 parameters) and "walker"
// (a leg controller on every leg plus couplings: 50 parameters, or 10 when a fixed
// evolved leg controller is given), each followed by the experiment's body genes, if it
// declares any (body/body_genes.hpp): then every genome walks its own body. Error = mean over trials of
// (distance at the body's maximum speed - distance travelled)^2, from random leg
// angles and neuron states; the sensor condition decides whether the leg-angle
// input is on, forced to zero (central pattern generator), or both (mixed).
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "evodyn/ctrnn/ctrnn.hpp"
#include "evodyn/eval/task.hpp"
#include "evodyn/tasks/walker/body.hpp"
#include "evodyn/tasks/walker/controller.hpp"
#include "evodyn/tasks/walker/genome_bodies.hpp"
#include "evodyn/tasks/walker/walk_settings.hpp"

namespace evodyn {

// The task.* keys of a locomotion experiment (their defaults live in the schema): the keys every
// walking task shares, and the planar body's.
struct WalkerSettings : WalkSettings {
  std::string model;
  double timestep{};              // 0: the model's
  FallenStance fallen_stance{};   // what a fallen body's planted legs do
  std::string leg_controller;     // walker only: fixed evolved leg controller (best.json)

  static WalkerSettings from_config(const Config& config);
};

// What every episode of a locomotion experiment shares: the compiled body (never written: each
// episode's InsectBody takes a private copy), its leg layout, the settings, a modular
// walker's fixed leg controller, and with body genes the genomes' bodies. The body and layout
// it holds are the task's MJCF as it is, the template of the genomes' bodies.
class WalkerModel final : public TaskModel {
 public:
  // coupled: the "walker" architecture (couplings between legs); else the "leg" one.
  WalkerModel(const Config& config, bool coupled);

  const std::vector<ParamSpec>& parameters() const override { return specs_; }
  double worst_error() const override;
  std::string fingerprint() const override;  // the body, any fixed leg controller and body genes
  std::unique_ptr<Episode> start_episode() const override;
  std::string progress_note() const override;  // with body genes: the bodies built and reused

  const WalkerSettings& settings() const { return settings_; }
  bool coupled() const { return coupled_; }
  const mjModel* body_model() const { return model_.get(); }
  const InsectLayout& layout() const { return layout_; }
  int neurons() const { return kLegNeurons * static_cast<int>(layout_.legs.size()); }
  double max_speed() const { return max_speed_; }
  double foot_down_threshold() const { return foot_down_threshold_; }
  // Modular walkers: the evolved leg controller copied to every leg (empty otherwise).
  const std::vector<double>& fixed_leg_params() const { return fixed_leg_params_; }
  // The parameters of the controller, which come first; the body genes follow.
  std::size_t controller_parameter_count() const { return specs_.size() - body_gene_count(); }
  // Null without body genes.
  const GenomeBodies* genome_bodies() const { return bodies_.get(); }
  // The body genes' values among a genome's parameters (empty without body genes).
  std::span<const double> body_gene_values(std::span<const double> params) const;

  // A start on `layout`, the layout of the body the episode walks.
  WalkStart draw_start(Rng& rng, const InsectLayout& layout) const;
  WalkStart draw_start(Rng& rng) const { return draw_start(rng, layout_); }
  double error_of(double distance, double duration) const;

 private:
  WalkerSettings settings_;
  bool coupled_;
  std::vector<double> fixed_leg_params_;
  std::vector<ParamSpec> specs_;
  SharedModel model_;
  InsectLayout layout_;
  double max_speed_;
  double foot_down_threshold_;
  std::shared_ptr<const GenomeBodies> bodies_;
  BodyBuildNote note_;

  std::size_t body_gene_count() const { return bodies_ ? bodies_->genes().size() : 0; }
};

class WalkerEpisode final : public Episode {
 public:
  explicit WalkerEpisode(const WalkerModel& model);

  double evaluate(std::span<const double> params, Rng& rng) override;
  // Trial numbering: start k with sensors as evolved; under "mixed", 2k with and 2k+1 without.
  void play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer) override;

  const WalkerModel& model() const { return model_; }
  InsectBody& body() { return body_; }
  const Ctrnn& network() const { return net_; }

  // Builds the network from a genome's parameters and, with body genes, puts it in its body.
  void configure(std::span<const double> params);
  // Runs one trial of the configured network; on_step() is called after the start and
  // after every step. Returns the forward distance travelled.
  template <class OnStep>
  double run(const WalkStart& start, bool sensors, double duration, OnStep&& on_step);
  double run(const WalkStart& start, bool sensors, double duration) {
    return run(start, sensors, duration, [] {});
  }

 private:
  void use_body(std::shared_ptr<const GenomeBody> body);

  const WalkerModel& model_;
  std::vector<double> leg_params_;
  std::shared_ptr<const GenomeBody> genome_body_;  // the body body_ copies; null: the model's
  InsectBody body_;
  Ctrnn net_;
  LocomotionDriver<InsectBody> driver_;
  WalkStart start_;
};

template <class OnStep>
double WalkerEpisode::run(const WalkStart& start, bool sensors, double duration, OnStep&& on_step) {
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

// The "leg" and "walker" task kinds.
TaskKind leg_task_kind();
TaskKind walker_task_kind();
// The model of a "leg" or "walker" experiment.
std::shared_ptr<const WalkerModel> load_walker_model(const Config& config);

}  // namespace evodyn
