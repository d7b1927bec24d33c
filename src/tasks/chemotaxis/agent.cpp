#include <algorithm>
#include <cmath>

#include "evodyn/body/chemotaxis_features.hpp"
#include "evodyn/sim/divergence.hpp"
#include "evodyn/tasks/chemotaxis/task.hpp"

namespace evodyn {
namespace {

double required_numeric(const mjModel* model, const std::string& source, const char* name) {
  const double value = custom_numeric(model, name, std::nan(""));
  if (std::isnan(value)) throw Error(source + ": missing <custom><numeric name=\"" + std::string(name) + "\"/>");
  return value;
}

int required_id(const mjModel* model, const std::string& source, mjtObj type, const char* kind,
                const std::string& name) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0) throw Error(source + ": missing " + kind + " \"" + name + "\"");
  return id;
}

ChemotaxisArena read_arena(const mjModel* model, const std::string& source) {
  ChemotaxisArena arena;
  arena.half_width = required_numeric(model, source, "arena_half_width");
  arena.patch_x = required_numeric(model, source, "patch_x");
  arena.patch_y = required_numeric(model, source, "patch_y");
  arena.patch_radius = required_numeric(model, source, "patch_radius");
  arena.body_radius = model->geom_size[3 * required_id(model, source, mjOBJ_GEOM, "geom", "body")];
  if (!(arena.half_width > arena.body_radius))
    throw Error(source + ": arena_half_width must exceed the body radius");
  if (std::abs(arena.patch_x) > arena.half_width || std::abs(arena.patch_y) > arena.half_width)
    throw Error(source + ": the patch centre lies outside the arena");
  return arena;
}

// The agent must be a body on slide x, slide y and hinge z, in that order, driven by two
// motors (left, right): the stepping code indexes qpos, qvel and ctrl directly.
void check_body_plan(const mjModel* model, const std::string& source) {
  if (model->nq != 3 || model->nv != 3 || model->nu != 2)
    throw Error(source + ": the chemotaxis agent needs exactly joints x, y, heading and motors left, right");
  const char* joints[] = {"x", "y", "heading"};
  for (int j = 0; j < 3; ++j)
    if (required_id(model, source, mjOBJ_JOINT, "joint", joints[j]) != j)
      throw Error(source + ": joints must be declared in the order x, y, heading");
  if (required_id(model, source, mjOBJ_ACTUATOR, "actuator", "left") != 0 ||
      required_id(model, source, mjOBJ_ACTUATOR, "actuator", "right") != 1)
    throw Error(source + ": actuators must be declared in the order left, right");
  required_id(model, source, mjOBJ_BODY, "body", "agent");
}

}  // namespace

double ChemotaxisArena::farthest_corner_distance() const {
  const double dx = half_width + std::abs(patch_x), dy = half_width + std::abs(patch_y);
  return std::hypot(dx, dy);
}

ChemotaxisModel::ChemotaxisModel(const Config& config)
    : model_path_(config.get_string("task.model")),
      architecture_(parse_chemotaxis_architecture(config.get_string("task.architecture"))),
      layout_(&chemotaxis_layout(architecture_)) {
  model_ = shared_simulation_model(model_path_);
  check_body_plan(model_.get(), model_path_);
  arena_ = read_arena(model_.get(), model_path_);
  const double decades = config.get_double("task.field_decades");
  field_ = ChemicalField::spanning(arena_.patch_x, arena_.patch_y, arena_.farthest_corner_distance(), decades);
  sensor_.transform = parse_sensor_transform(config.get_string("task.sensor_transform"));
  sensor_.gain = config.get_double("task.sensor_gain");
  sensor_.decades = decades;
  for (const auto& site : layout_->sensor_sites)
    sensor_site_ids_.push_back(required_id(model_.get(), model_path_, mjOBJ_SITE, "site", site));
  parameters_ = chemotaxis_task_parameters(config);
  starts_ = chemotaxis_starts(config, arena_);
  steps_ = steps_for(config.get_double("task.duration"));
  jitter_ = config.get_double("task.duration_jitter");
  const auto& range = config.get_list("task.neuron_state_range");
  if (range.size() != 2 || range[0] > range[1])
    throw Error(config.source() + ": task.neuron_state_range: must be [lo, hi] with lo <= hi");
  state_lo_ = range[0];
  state_hi_ = range[1];
  if (BodyGenes genes = BodyGenes::from_config(config, chemotaxis_feature_table()); !genes.empty())
    bodies_ = std::make_shared<const ChemotaxisGenomeBodies>(std::move(genes), model_path_, arena_.body_radius,
                                                             layout_->sensor_sites, config.source());
}

int ChemotaxisModel::steps_for(double duration) const {
  return static_cast<int>(std::lround(duration / dt()));
}

ChemotaxisAgent::ChemotaxisAgent(const ChemotaxisModel& model)
    : world_(model),
      model_(model.shared_simulation()),
      data_(make_data(model_.get())),
      intensity_(model.sensor_site_ids().size(), 0.0) {
  network_.resize(model.layout().neurons);
}

const ChemotaxisArena& ChemotaxisAgent::arena() const { return world_.arena(); }
const ChemotaxisLayout& ChemotaxisAgent::layout() const { return world_.layout(); }
const mjModel* ChemotaxisAgent::model() const { return model_.get(); }
double ChemotaxisAgent::dt() const { return world_.dt(); }

int ChemotaxisAgent::steps_for(double duration) const { return world_.steps_for(duration); }

void ChemotaxisAgent::set_parameters(std::span<const double> params) {
  const ChemotaxisGenomeBodies* bodies = world_.genome_bodies();
  if (!bodies) {
    build_chemotaxis_network(world_.architecture(), params, network_);
    return;
  }
  if (params.size() != world_.parameters().size())
    throw Error("chemotaxis: " + std::to_string(params.size()) + " parameters given, the task needs " +
                std::to_string(world_.parameters().size()) + " (" + std::to_string(world_.controller_parameter_count()) +
                " of the network, then " + std::to_string(bodies->genes().size()) + " body genes)");
  build_chemotaxis_network(world_.architecture(), params.first(world_.controller_parameter_count()), network_);
  const auto genes = world_.body_gene_values(params);
  use_body(bodies->body(genes), genes);
}

void ChemotaxisAgent::use_body(std::shared_ptr<const ChemotaxisGenomeBody> body, std::span<const double> gene_values) {
  if (body == genome_body_) return;
  model_ = body->simulation;
  // Same sizes as the template's, but the data is made for the model it steps.
  data_ = make_data(model_.get());
  display_model_.reset();
  display_data_.reset();
  gene_values_.assign(gene_values.begin(), gene_values.end());
  genome_body_ = std::move(body);
}

void ChemotaxisAgent::reset(const ChemotaxisStart& start, std::span<const double> neuron_states) {
  mj_resetData(model(), data_.get());
  const double limit = arena().limit();
  data_->qpos[0] = std::clamp(start.x, -limit, limit);
  data_->qpos[1] = std::clamp(start.y, -limit, limit);
  data_->qpos[2] = start.heading;
  for (int i = 0; i < network_.size(); ++i) network_.set_state(i, neuron_states[i]);
  for (int i = 0; i < network_.size(); ++i) network_.set_input(i, 0.0);
}

void ChemotaxisAgent::step() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const ChemotaxisLayout& layout = world_.layout();
  const std::vector<int>& sites = world_.sensor_site_ids();
  mj_step1(m, d);
  for (std::size_t k = 0; k < sites.size(); ++k) {
    const double* p = d->site_xpos + 3 * sites[k];
    intensity_[k] = world_.field().intensity(p[0], p[1]);
    network_.set_input(layout.sensor_neurons[k], world_.sensor_model().input(intensity_[k]));
  }
  network_.step(m->opt.timestep);
  d->ctrl[0] = network_.output(layout.motor_left);
  d->ctrl[1] = network_.output(layout.motor_right);
  mj_step2(m, d);
  // Boundary rule: the centre is held one body radius inside the arena; the velocity
  // component into the wall is dropped so observers see the motion that happened.
  const double limit = world_.arena().limit();
  for (int axis = 0; axis < 2; ++axis) {
    if (d->qpos[axis] > limit || d->qpos[axis] < -limit) {
      d->qpos[axis] = std::clamp(d->qpos[axis], -limit, limit);
      d->qvel[axis] = 0.0;
    }
  }
}

void ChemotaxisAgent::show(StepObserver& observer, double time) {
  if (!display_model_) {
    display_model_ = genome_body_ ? world_.genome_bodies()->display_model(gene_values_) : shared_model(world_.model_path());
    display_data_ = make_data(display_model_.get());
  }
  const mjModel* m = display_model_.get();
  mjData* shown = display_data_.get();
  // Display-only geoms add no joints, actuators or state: the state copies across as it is.
  mju_copy(shown->qpos, data_->qpos, m->nq);
  mju_copy(shown->qvel, data_->qvel, m->nv);
  mju_copy(shown->ctrl, data_->ctrl, m->nu);
  shown->time = data_->time;
  mj_kinematics(m, shown);
  observer.on_step(m, shown, time);
}

void ChemotaxisAgent::check_finite() const { check_divergence(model(), data_.get(), "chemotaxis"); }

double ChemotaxisAgent::distance_to_patch() const {
  return std::hypot(x() - arena().patch_x, y() - arena().patch_y);
}

}  // namespace evodyn
