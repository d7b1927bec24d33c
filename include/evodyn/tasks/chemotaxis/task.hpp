#pragma once
// Chemotaxis (section 3): a circular agent with chemical sensors and two motors must find
// and stay at a food patch in a square arena. ChemotaxisModel holds what every episode
// shares; a ChemotaxisEpisode (one per worker) runs a ChemotaxisAgent, the simulation of
// one agent (MJCF world + CTRNN), and scores a genome as the mean squared distance to the
// patch centre after a fixed time from predetermined starts, with randomized neuron states.
//
// One control step: mj_step1 (positions of the current state), read the sensor sites,
// feed the intensities to the sensory neurons, Euler-step the CTRNN, write the motor
// outputs to ctrl, mj_step2 (integrate), clamp the centre inside the arena. Sensing and
// integration therefore see the same state; mj_step1 + mj_step2 is exactly mj_step.
// The simulated model is the MJCF without its display-only geoms (load_simulation_model);
// observers are shown the full model. With body genes (the sensor angle, the motor offset:
// tasks/chemotaxis/genome_bodies.hpp) the genome ends with them and each genome runs on its own
// body, simulated and shown alike.
#include <span>
#include <vector>

#include "evodyn/config/config.hpp"
#include "evodyn/ctrnn/ctrnn.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/eval/task.hpp"
#include "evodyn/tasks/chemotaxis/field.hpp"
#include "evodyn/tasks/chemotaxis/genome_bodies.hpp"
#include "evodyn/tasks/chemotaxis/network.hpp"

namespace evodyn {

// Where a trial begins: position in px, heading in radians (0 = +x, counterclockwise).
struct ChemotaxisStart {
  double x = 0.0, y = 0.0, heading = 0.0;
};

// The world's geometry, read from the MJCF.
struct ChemotaxisArena {
  double half_width = 0.0;
  double body_radius = 0.0;
  double patch_x = 0.0, patch_y = 0.0, patch_radius = 0.0;
  // The agent's centre stays within +-limit on both axes.
  double limit() const { return half_width - body_radius; }
  double farthest_corner_distance() const;
};

class ChemotaxisModel;

// One agent in its world: the episode-side state (mjData, network, sensor readings), stepped
// without allocating, over a model it only reads.
class ChemotaxisAgent {
 public:
  explicit ChemotaxisAgent(const ChemotaxisModel& model);

  const ChemotaxisArena& arena() const;
  const ChemotaxisLayout& layout() const;
  double dt() const;
  int steps_for(double duration) const;

  // Builds the network from a genome's parameters and, with body genes, moves to its body.
  void set_parameters(std::span<const double> params);
  // Places the agent (clamped into the arena), zeroes its velocity and sets the neuron states.
  void reset(const ChemotaxisStart& start, std::span<const double> neuron_states);
  void step();
  // Throws SimulationDiverged if the simulation diverged (sim/divergence.hpp).
  void check_finite() const;

  double x() const { return data_->qpos[0]; }
  double y() const { return data_->qpos[1]; }
  double heading() const { return data_->qpos[2]; }
  double turn_rate() const { return data_->qvel[2]; }
  double distance_to_patch() const;
  // Intensity read by sensor k at the last step.
  double sensor_intensity(int k) const { return intensity_[k]; }
  const Ctrnn& network() const { return network_; }
  // The simulated model (no display-only geoms) of the body the agent is in, and its state.
  const mjModel* model() const;
  const mjData* data() const { return data_.get(); }
  // Shows `observer` the present state on the full MJCF, display-only geoms included
  // (loaded on first use, so evaluations never pay for it).
  void show(StepObserver& observer, double time);

 private:
  void use_body(std::shared_ptr<const ChemotaxisGenomeBody> body, std::span<const double> gene_values);

  const ChemotaxisModel& world_;
  SharedModel model_;  // the template's, or the genome body's
  std::shared_ptr<const ChemotaxisGenomeBody> genome_body_;  // null: the template
  std::vector<double> gene_values_;                          // of genome_body_
  DataPtr data_;
  SharedModel display_model_;
  DataPtr display_data_;
  std::vector<double> intensity_;
  Ctrnn network_;
};

// What every chemotaxis episode of an experiment shares: the compiled world, the arena, the
// field and sensor transform, the architecture, the trial starts and lengths.
class ChemotaxisModel final : public TaskModel {
 public:
  explicit ChemotaxisModel(const Config& config);

  const std::vector<ParamSpec>& parameters() const override { return parameters_; }
  double worst_error() const override;
  std::string fingerprint() const override;  // the simulated body and arena, and any body genes
  std::unique_ptr<Episode> start_episode() const override;
  std::string progress_note() const override;  // with body genes: the bodies built and reused

  // The template: the task's MJCF as it is, simulated without its display-only geoms. Genomes'
  // bodies differ from it in site positions only, so its site ids, arena and plan are theirs.
  const mjModel* simulation_model() const { return model_.get(); }
  const SharedModel& shared_simulation() const { return model_; }
  const std::string& model_path() const { return model_path_; }
  const ChemotaxisArena& arena() const { return arena_; }
  const ChemicalField& field() const { return field_; }
  const SensorModel& sensor_model() const { return sensor_; }
  ChemotaxisArchitecture architecture() const { return architecture_; }
  const ChemotaxisLayout& layout() const { return *layout_; }
  const std::vector<int>& sensor_site_ids() const { return sensor_site_ids_; }
  const std::vector<ChemotaxisStart>& starts() const { return starts_; }
  int steps() const { return steps_; }
  double dt() const { return model_->opt.timestep; }
  int steps_for(double duration) const;
  // The parameters of the controller, which come first; the body genes follow.
  std::size_t controller_parameter_count() const { return parameters_.size() - body_gene_count(); }
  // Null without body genes.
  const ChemotaxisGenomeBodies* genome_bodies() const { return bodies_.get(); }
  // The body genes' values among a genome's parameters (empty without body genes).
  std::span<const double> body_gene_values(std::span<const double> params) const {
    return params.subspan(controller_parameter_count());
  }

  // Length of one evolution trial: task.duration, jittered by task.duration_jitter.
  int trial_steps(Rng& rng) const;
  // Draws neuron states (uniform in task.neuron_state_range) into `states`.
  void draw_states(Rng& rng, std::span<double> states) const;
  // A start uniform over the arena with a uniform heading.
  ChemotaxisStart random_start(Rng& rng) const;

 private:
  std::string model_path_;
  SharedModel model_;
  ChemotaxisArena arena_;
  ChemicalField field_;
  SensorModel sensor_;
  ChemotaxisArchitecture architecture_;
  const ChemotaxisLayout* layout_;
  std::vector<int> sensor_site_ids_;
  std::vector<ParamSpec> parameters_;
  std::vector<ChemotaxisStart> starts_;
  double state_lo_, state_hi_;
  int steps_;
  double jitter_;
  std::shared_ptr<const ChemotaxisGenomeBodies> bodies_;
  BodyBuildNote note_;

  std::size_t body_gene_count() const { return bodies_ ? bodies_->genes().size() : 0; }
};

class ChemotaxisEpisode final : public Episode {
 public:
  explicit ChemotaxisEpisode(const ChemotaxisModel& model);

  double evaluate(std::span<const double> params, Rng& rng) override;
  void play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer) override;

  // One trial from `start` for `steps` steps, neuron states drawn from rng; returns the
  // final distance to the patch centre. The observer (if any) sees every step.
  double run_trial(const ChemotaxisStart& start, Rng& rng, int steps, StepObserver* observer);

  const ChemotaxisModel& model() const { return model_; }
  ChemotaxisAgent& agent() { return agent_; }
  const ChemotaxisAgent& agent() const { return agent_; }

 private:
  const ChemotaxisModel& model_;
  ChemotaxisAgent agent_;
  std::vector<double> states_;
};

// The chemotaxis task kind: its keys, parameters and model.
TaskKind chemotaxis_task_kind();
// The parameters of a chemotaxis experiment: the architecture's, then its body genes'.
std::vector<ParamSpec> chemotaxis_task_parameters(const Config& config);
// The trial starts of a config: task.starts if given (x, y, heading in degrees, flattened),
// else task.start_count points evenly spaced in angle from 45 degrees, start k at entry
// k mod n of task.start_distance (fractions of the half-diagonal); the first heads
// task.start_heading_offset degrees off the direction of the patch and each next one turns a
// further 360 / start_count degrees, so some start facing away from the patch (agents
// evolved only on starts facing the patch fail from behind).
std::vector<ChemotaxisStart> chemotaxis_starts(const Config& config, const ChemotaxisArena& arena);

}  // namespace evodyn
