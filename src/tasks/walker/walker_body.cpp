#include <algorithm>
#include <cmath>

#include "evodyn/task.hpp"
#include "evodyn/tasks/walker_body.hpp"

namespace evodyn {
namespace {

constexpr float kFootDownRgba[4] = {0.12f, 0.12f, 0.12f, 1.0f};

double cross(const double* o, const double* a, const double* b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Inclusive: a centre of mass exactly on an edge of the support counts as supported.
bool in_triangle(const double* p, const double* a, const double* b, const double* c) {
  const double d1 = cross(a, b, p), d2 = cross(b, c, p), d3 = cross(c, a, p);
  const bool has_neg = d1 < 0 || d2 < 0 || d3 < 0;
  const bool has_pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(has_neg && has_pos);
}

}  // namespace

InsectBody::InsectBody(const mjModel* model, const std::string& source, double timestep)
    : model_(copy_model(model)), layout_(InsectLayout::from_model(model, source)) {
  if (timestep > 0) model_->opt.timestep = timestep;
  data_ = make_data(model_.get());
  const std::size_t legs = layout_.legs.size();
  command_.assign(legs, 0.0);
  down_.assign(legs, 0);
  const std::size_t most_frozen = layout_.torso_qpos.size() + 2 * legs;
  frozen_qpos_.reserve(most_frozen);
  frozen_dof_.reserve(most_frozen);
  frozen_values_.reserve(most_frozen);
  for (const auto& leg : layout_.legs)
    up_rgba_.insert(up_rgba_.end(), model_->geom_rgba + 4 * leg.foot_geom, model_->geom_rgba + 4 * leg.foot_geom + 4);
  std::vector<double> zero(legs, 0.0);
  reset(zero);
}

double InsectBody::dt() const { return model_->opt.timestep; }

void InsectBody::reset(std::span<const double> angles) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  for (int i = 0; i < leg_count(); ++i) {
    const LegLayout& leg = layout_.legs[i];
    // The pin switch and the hip limit live in the model, which mj_resetData leaves alone.
    m->eq_active[leg.pin] = 0;
    m->jnt_limited[leg.hip_joint] = 1;
    std::copy_n(up_rgba_.data() + 4 * i, 4, m->geom_rgba + 4 * leg.foot_geom);
    down_[i] = 0;
    command_[i] = 0.0;
    d->qpos[leg.hip_qpos] = std::clamp(angles[i], leg.angle_min, leg.angle_max);
  }
  steps_ = 0;
  mj_kinematics(m, d);
}

void InsectBody::set_foot(int index, bool down) {
  if (foot_down(index) == down) return;
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const LegLayout& leg = layout_.legs[index];
  down_[index] = down;
  if (down) {
    // Pin the constraint's anchor on the foot to the world point where it is now
    // (kinematics are current: step() and reset() end with mj_kinematics).
    double* eq = m->eq_data + mjNEQDATA * leg.pin;
    mju_rotVecMat(eq + 3, eq, d->xmat + 9 * leg.foot_body);
    mju_addTo3(eq + 3, d->xpos + 3 * leg.foot_body);
    m->eq_active[leg.pin] = 1;
    d->qvel[leg.hip_dof] = 0.0;
    d->qvel[leg.stretch_dof] = 0.0;
    m->jnt_limited[leg.hip_joint] = 0;  // a supporting leg may be dragged past its range
    std::copy_n(kFootDownRgba, 4, m->geom_rgba + 4 * leg.foot_geom);
  } else {
    m->eq_active[leg.pin] = 0;
    d->qpos[leg.stretch_qpos] = 0.0;
    d->qvel[leg.stretch_dof] = 0.0;
    d->qpos[leg.hip_qpos] = std::clamp(d->qpos[leg.hip_qpos], leg.angle_min, leg.angle_max);
    m->jnt_limited[leg.hip_joint] = 1;
    std::copy_n(up_rgba_.data() + 4 * index, 4, m->geom_rgba + 4 * leg.foot_geom);
  }
}

double InsectBody::leg_angle(int leg) const { return data_->qpos[layout_.legs[leg].angle_qpos]; }
double InsectBody::body_x() const { return data_->qpos[layout_.forward_qpos]; }
double InsectBody::body_velocity() const { return data_->qvel[layout_.forward_dof]; }

bool InsectBody::stable() const {
  if (leg_count() == 1) return foot_down(0);  // the paper's one-legged insect (section 5.2)
  const double* com = data_->xipos + 3 * layout_.torso_body;
  const double* eq_data = model_->eq_data;
  const int legs = leg_count();
  auto anchor = [&](int i) { return eq_data + mjNEQDATA * layout_.legs[i].pin + 3; };
  // The centre of mass is inside the convex hull of the down feet exactly when it is
  // inside some triangle of them (Caratheodory); six legs make at most 20 triangles.
  for (int a = 0; a < legs; ++a) {
    if (!down_[a]) continue;
    for (int b = a + 1; b < legs; ++b) {
      if (!down_[b]) continue;
      for (int c = b + 1; c < legs; ++c)
        if (down_[c] && in_triangle(com, anchor(a), anchor(b), anchor(c))) return true;
    }
  }
  return false;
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

void InsectBody::check_divergence() const {
  const mjData* d = data_.get();
  const bool warned = d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
                      d->warning[mjWARN_BADQPOS].number > 0;
  if (warned || !std::isfinite(body_x()) || !std::isfinite(body_velocity()))
    throw SimulationDiverged("insect simulation diverged at t = " + std::to_string(time()));
}

void InsectBody::step() {
  mjModel* m = model_.get();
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
  check_divergence();
  // mj_step leaves positions from before its integration; the next foot toggles and
  // stability test need the current ones.
  mj_kinematics(m, d);
}

}  // namespace evodyn
