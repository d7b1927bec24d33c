#include <algorithm>
#include <cmath>

#include "evodyn/tasks/chemotaxis.hpp"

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

ChemotaxisAgent::ChemotaxisAgent(const Config& config)
    : architecture_(parse_chemotaxis_architecture(config.get_string("task.architecture"))),
      layout_(&chemotaxis_layout(architecture_)) {
  const std::string& path = config.get_string("task.model");
  model_path_ = path;
  model_ = load_simulation_model(path);
  check_body_plan(model_.get(), path);
  data_ = make_data(model_.get());
  arena_ = read_arena(model_.get(), path);
  const double decades = config.get_double("task.field_decades");
  field_ = ChemicalField::spanning(arena_.patch_x, arena_.patch_y, arena_.farthest_corner_distance(), decades);
  sensor_.transform = parse_sensor_transform(config.get_string("task.sensor_transform"));
  sensor_.gain = config.get_double("task.sensor_gain");
  sensor_.decades = decades;
  for (const auto& site : layout_->sensor_sites)
    sensor_site_ids_.push_back(required_id(model_.get(), path, mjOBJ_SITE, "site", site));
  intensity_.assign(sensor_site_ids_.size(), 0.0);
  network_.resize(layout_->neurons);
}

int ChemotaxisAgent::steps_for(double duration) const {
  return static_cast<int>(std::lround(duration / dt()));
}

void ChemotaxisAgent::set_parameters(std::span<const double> params) {
  build_chemotaxis_network(architecture_, params, network_);
}

void ChemotaxisAgent::reset(const ChemotaxisStart& start, std::span<const double> neuron_states) {
  mj_resetData(model_.get(), data_.get());
  const double limit = arena_.limit();
  data_->qpos[0] = std::clamp(start.x, -limit, limit);
  data_->qpos[1] = std::clamp(start.y, -limit, limit);
  data_->qpos[2] = start.heading;
  for (int i = 0; i < network_.size(); ++i) network_.set_state(i, neuron_states[i]);
  for (int i = 0; i < network_.size(); ++i) network_.set_input(i, 0.0);
}

void ChemotaxisAgent::step() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_step1(m, d);
  for (std::size_t k = 0; k < sensor_site_ids_.size(); ++k) {
    const double* p = d->site_xpos + 3 * sensor_site_ids_[k];
    intensity_[k] = field_.intensity(p[0], p[1]);
    network_.set_input(layout_->sensor_neurons[k], sensor_.input(intensity_[k]));
  }
  network_.step(m->opt.timestep);
  d->ctrl[0] = network_.output(layout_->motor_left);
  d->ctrl[1] = network_.output(layout_->motor_right);
  mj_step2(m, d);
  // Boundary rule: the centre is held one body radius inside the arena; the velocity
  // component into the wall is dropped so observers see the motion that happened.
  const double limit = arena_.limit();
  for (int axis = 0; axis < 2; ++axis) {
    if (d->qpos[axis] > limit || d->qpos[axis] < -limit) {
      d->qpos[axis] = std::clamp(d->qpos[axis], -limit, limit);
      d->qvel[axis] = 0.0;
    }
  }
}

void ChemotaxisAgent::show(StepObserver& observer, double time) {
  if (!display_model_) {
    display_model_ = load_model(model_path_);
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

void ChemotaxisAgent::check_finite() const {
  const mjData* d = data_.get();
  const int flagged = d->warning[mjWARN_BADQACC].number + d->warning[mjWARN_BADQVEL].number +
                      d->warning[mjWARN_BADQPOS].number;
  if (flagged > 0 || !std::isfinite(d->qpos[0] + d->qpos[1] + d->qpos[2]))
    throw SimulationDiverged("chemotaxis: simulation diverged");
}

double ChemotaxisAgent::distance_to_patch() const {
  return std::hypot(x() - arena_.patch_x, y() - arena_.patch_y);
}

}  // namespace evodyn
