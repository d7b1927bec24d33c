#include <algorithm>
#include <cmath>

#include "evodyn/sim/divergence.hpp"
#include "evodyn/sim/foot_pin.hpp"
#include "evodyn/sim/support_polygon.hpp"
#include "evodyn/tasks/walker/body.hpp"

namespace evodyn {

InsectBody::InsectBody(const mjModel* model, const InsectLayout& layout, double timestep)
    : private_model_(copy_model(model)), layout_(layout) {
  if (timestep > 0) private_model_->opt.timestep = timestep;
  data_ = make_data(private_model_.get());
  const std::size_t legs = layout_.legs.size();
  command_.assign(legs, 0.0);
  down_.assign(legs, 0);
  const std::size_t most_frozen = layout_.torso_qpos.size() + 2 * legs;
  frozen_qpos_.reserve(most_frozen);
  frozen_dof_.reserve(most_frozen);
  frozen_values_.reserve(most_frozen);
  down_anchors_.reserve(legs);
  std::vector<double> zero(legs, 0.0);
  reset(zero);
}

double InsectBody::dt() const { return private_model_->opt.timestep; }

void InsectBody::reset(std::span<const double> angles) {
  mjModel* m = private_model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  for (int i = 0; i < leg_count(); ++i) {
    const LegLayout& leg = layout_.legs[i];
    // The pin switch and the hip limit live in the model, which mj_resetData leaves alone.
    lift_foot(m, leg.pin);
    m->jnt_limited[leg.hip_joint] = 1;
    down_[i] = 0;
    command_[i] = 0.0;
    d->qpos[leg.hip_qpos] = std::clamp(angles[i], leg.angle_min, leg.angle_max);
  }
  steps_ = 0;
  mj_kinematics(m, d);
}

void InsectBody::set_foot(int index, bool down) {
  if (foot_down(index) == down) return;
  mjModel* m = private_model_.get();
  mjData* d = data_.get();
  const LegLayout& leg = layout_.legs[index];
  down_[index] = down;
  if (down) {
    // Kinematics are current: step() and reset() end with mj_kinematics.
    plant_foot(m, d, leg.pin, leg.foot_body);
    d->qvel[leg.hip_dof] = 0.0;
    d->qvel[leg.stretch_dof] = 0.0;
    m->jnt_limited[leg.hip_joint] = 0;  // a supporting leg may be dragged past its range
  } else {
    lift_foot(m, leg.pin);
    d->qpos[leg.stretch_qpos] = 0.0;
    d->qvel[leg.stretch_dof] = 0.0;
    d->qpos[leg.hip_qpos] = std::clamp(d->qpos[leg.hip_qpos], leg.angle_min, leg.angle_max);
    m->jnt_limited[leg.hip_joint] = 1;
  }
}

double InsectBody::leg_angle(int leg) const { return data_->qpos[layout_.legs[leg].angle_qpos]; }
double InsectBody::body_x() const { return data_->qpos[layout_.forward_qpos]; }
double InsectBody::body_velocity() const { return data_->qvel[layout_.forward_dof]; }

bool InsectBody::stable() const {
  if (leg_count() == 1) return foot_down(0);  // the paper's one-legged insect (section 5.2)
  down_anchors_.clear();
  for (int i = 0; i < leg_count(); ++i)
    if (down_[i]) down_anchors_.push_back(pin_anchor(private_model_.get(), layout_.legs[i].pin));
  return over_support_polygon(data_->xipos + 3 * layout_.torso_body, down_anchors_);
}

void InsectBody::apply_commands() {
  const mjData* d = data_.get();
  for (int i = 0; i < leg_count(); ++i) {
    const LegLayout& leg = layout_.legs[i];
    double command = command_[i];
    if (down_[i]) {
      // A stance leg applies force only inside its range, or when pushing back into it
      // (in stance, as in swing, a positive command moves the angle forward).
      const double angle = d->qpos[leg.hip_qpos];
      if ((angle > leg.angle_max && command > 0) || (angle < leg.angle_min && command < 0)) command = 0.0;
    }
    data_->ctrl[leg.actuator] = command;
  }
}

// A body that is not statically supported has fallen: it and its stance legs (which
// are rigidly tied to it through their pins) do not move, and its velocity is zero.
void InsectBody::freeze_supported_parts() {
  mjData* d = data_.get();
  frozen_qpos_.clear();
  frozen_dof_.clear();
  frozen_qpos_.insert(frozen_qpos_.end(), layout_.torso_qpos.begin(), layout_.torso_qpos.end());
  frozen_dof_.insert(frozen_dof_.end(), layout_.torso_dof.begin(), layout_.torso_dof.end());
  for (int i = 0; i < leg_count(); ++i) {
    if (!down_[i]) continue;
    const LegLayout& leg = layout_.legs[i];
    frozen_qpos_.push_back(leg.hip_qpos);
    frozen_qpos_.push_back(leg.stretch_qpos);
    frozen_dof_.push_back(leg.hip_dof);
    frozen_dof_.push_back(leg.stretch_dof);
  }
  frozen_values_.clear();
  for (int q : frozen_qpos_) frozen_values_.push_back(d->qpos[q]);
  for (int v : frozen_dof_) d->qvel[v] = 0.0;
}

void InsectBody::restore_frozen_parts() {
  mjData* d = data_.get();
  for (std::size_t k = 0; k < frozen_qpos_.size(); ++k) d->qpos[frozen_qpos_[k]] = frozen_values_[k];
  for (int v : frozen_dof_) d->qvel[v] = 0.0;
}

void InsectBody::step() {
  mjModel* m = private_model_.get();
  mjData* d = data_.get();
  const bool supported = stable();
  apply_commands();
  if (!supported) freeze_supported_parts();
  mj_step(m, d);
  if (!supported) restore_frozen_parts();
  for (int i = 0; i < leg_count(); ++i) {
    if (down_[i]) continue;
    // A swinging leg keeps its length; only a supporting leg stretches.
    const LegLayout& leg = layout_.legs[i];
    d->qpos[leg.stretch_qpos] = 0.0;
    d->qvel[leg.stretch_dof] = 0.0;
  }
  ++steps_;
  check_divergence(m, d, "insect");
  // mj_step leaves positions from before its integration; the next foot toggles and
  // stability test need the current ones.
  mj_kinematics(m, d);
}

}  // namespace evodyn
