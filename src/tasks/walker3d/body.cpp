#include "evodyn/tasks/walker3d/body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "evodyn/sim/divergence.hpp"

namespace evodyn {
namespace {

// Roll, pitch and yaw (z-y-x) of a unit quaternion (w, x, y, z).
Attitude attitude_of(const double* q) {
  const double roll = std::atan2(2 * (q[0] * q[1] + q[2] * q[3]), 1 - 2 * (q[1] * q[1] + q[2] * q[2]));
  const double pitch = std::asin(std::clamp(2 * (q[0] * q[2] - q[3] * q[1]), -1.0, 1.0));
  const double yaw = std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
  return {roll, pitch, yaw};
}

double wrapped(double angle) { return std::remainder(angle, 2 * std::numbers::pi); }

}  // namespace

Insect3dBody::Insect3dBody(const mjModel* model, const Insect3dLayout& layout, double control_step,
                           double min_double_stance)
    : model_(model),
      data_(make_data(model)),
      layout_(layout),
      control_step_(control_step),
      substeps_(std::max(1, static_cast<int>(std::lround(control_step / model->opt.timestep)))),
      min_double_stance_(min_double_stance),
      command_(layout.legs.size(), 0.0),
      wanted_down_(layout.legs.size(), 1),
      down_(layout.legs.size(), 1),
      touching_(layout.legs.size(), 0),
      touching_now_(layout.legs.size(), 0),
      touch_time_(layout.legs.size(), 0.0),
      foot_before_(2 * layout.legs.size(), 0.0) {}

void Insect3dBody::set_command(int leg, double command) { command_[leg] = command; }

double Insect3dBody::leg_angle(int leg) const { return data_->qpos[layout_.legs[leg].hip_qpos]; }

Attitude Insect3dBody::attitude() const { return attitude_of(data_->qpos + layout_.torso_qpos + 3); }

void Insect3dBody::reset(std::span<const double> angles, double settle) {
  mjData* d = data_.get();
  mj_resetData(model_, d);
  for (int leg = 0; leg < leg_count(); ++leg) {
    const Leg3dLayout& l = layout_.legs[leg];
    d->qpos[l.hip_qpos] = std::clamp(angles[leg], l.angle_min, l.angle_max);
  }
  // Every foot starts on the floor (z = 0) with its servo pressed as far as its share of the
  // weight presses it, so the body neither drops nor is thrown up by six preloaded springs.
  mj_kinematics(model_, d);
  const double share = mj_getTotalmass(model_) * -model_->opt.gravity[2] / leg_count();
  double raise = 0.0;
  for (const Leg3dLayout& l : layout_.legs) {
    const double kp = model_->actuator_gainprm[mjNGAIN * l.lift];
    d->qpos[l.lift_qpos] = layout_.foot_down_target + share / kp;
    const double foot_bottom = d->geom_xpos[3 * l.foot_geom + 2] - model_->geom_size[3 * l.foot_geom];
    raise -= (foot_bottom + d->qpos[l.lift_qpos]) / leg_count();
  }
  d->qpos[layout_.torso_qpos + 2] += raise;
  std::fill(wanted_down_.begin(), wanted_down_.end(), 1);
  std::fill(down_.begin(), down_.end(), 1);
  std::fill(touching_.begin(), touching_.end(), 0);
  std::fill(touch_time_.begin(), touch_time_.end(), 0.0);
  for (int leg = 0; leg < leg_count(); ++leg) set_command(leg, 0.0);
  belly_touching_ = false;
  const long settle_steps = std::lround(settle / control_step_);
  for (long k = 0; k < settle_steps; ++k) step();
  steps_ = 0;
  record_ = {};
  foot_path_ = body_path_ = 0.0;
  start_[0] = d->qpos[layout_.torso_qpos];
  start_[1] = d->qpos[layout_.torso_qpos + 1];
  start_heading_ = attitude().yaw;
}

void Insect3dBody::apply_switch_rule() {
  // A foot lifts only once the feet the controller holds down have landed and stood together for
  // the double stance: lifting at once, as the planar body may, tips the body onto its new feet
  // before they bear it.
  bool landed = true;
  for (int leg = 0; leg < leg_count(); ++leg)
    if (wanted_down_[leg] && touch_time_[leg] < min_double_stance_) landed = false;
  for (int leg = 0; leg < leg_count(); ++leg) {
    const Leg3dLayout& l = layout_.legs[leg];
    if (wanted_down_[leg]) down_[leg] = 1;
    else if (landed) down_[leg] = 0;
    data_->ctrl[l.lift] = down_[leg] ? layout_.foot_down_target : layout_.foot_up_target;
    // A leg held down to be lifted waits with its hip idle: its swing command, forward, would
    // push the body back through the foot still on the floor.
    const bool waiting = down_[leg] && !wanted_down_[leg];
    data_->ctrl[l.swing] = waiting ? 0.0 : command_[leg];
  }
}

void Insect3dBody::read_contacts() {
  // mj_step leaves the contacts and positions of the state the step began from; comparing them
  // step to step measures the slip without another pass of MuJoCo's kinematics.
  const mjData* d = data_.get();
  const double dt = model_->opt.timestep;
  bool belly = false;
  std::fill(touching_now_.begin(), touching_now_.end(), 0);
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    if (g1 == layout_.belly_geom || g2 == layout_.belly_geom) belly = true;
    for (int leg = 0; leg < leg_count(); ++leg)
      if (g1 == layout_.legs[leg].foot_geom || g2 == layout_.legs[leg].foot_geom) touching_now_[leg] = 1;
  }
  const double* torso = d->xpos + 3 * layout_.torso_body;
  const double body_step = std::hypot(torso[0] - body_before_[0], torso[1] - body_before_[1]);
  for (int leg = 0; leg < leg_count(); ++leg) {
    const double* foot = d->geom_xpos + 3 * layout_.legs[leg].foot_geom;
    const bool now = touching_now_[leg] != 0;
    if (touching_[leg] && now) {
      foot_path_ += std::hypot(foot[0] - foot_before_[2 * leg], foot[1] - foot_before_[2 * leg + 1]);
      body_path_ += body_step;
    }
    foot_before_[2 * leg] = foot[0];
    foot_before_[2 * leg + 1] = foot[1];
    touch_time_[leg] = now ? touch_time_[leg] + dt : 0.0;
    touching_[leg] = now;
  }
  body_before_[0] = torso[0];
  body_before_[1] = torso[1];
  if (belly && !belly_touching_) ++record_.falls;
  if (belly) record_.fallen_time += dt;
  belly_touching_ = belly;
}

void Insect3dBody::physics_step() {
  apply_switch_rule();
  mj_step(model_, data_.get());
  check_divergence(model_, data_.get(), "walker3d body");
  read_contacts();
}

void Insect3dBody::note_attitude() {
  const Attitude a = attitude();
  record_.max_roll = std::max(record_.max_roll, std::abs(a.roll));
  record_.max_pitch = std::max(record_.max_pitch, std::abs(a.pitch));
}

void Insect3dBody::step() {
  for (int k = 0; k < substeps_; ++k) physics_step();
  note_attitude();
  ++steps_;
}

double Insect3dBody::distance() const {
  const double dx = data_->qpos[layout_.torso_qpos] - start_[0];
  const double dy = data_->qpos[layout_.torso_qpos + 1] - start_[1];
  return dx * std::cos(start_heading_) + dy * std::sin(start_heading_);
}

double Insect3dBody::sideways() const {
  const double dx = data_->qpos[layout_.torso_qpos] - start_[0];
  const double dy = data_->qpos[layout_.torso_qpos + 1] - start_[1];
  return -dx * std::sin(start_heading_) + dy * std::cos(start_heading_);
}

const Walk3dRecord& Insect3dBody::record() {
  record_.distance = distance();
  record_.sideways = sideways();
  record_.heading_drift = wrapped(attitude().yaw - start_heading_);
  record_.slip = body_path_ > 0 ? foot_path_ / body_path_ : 0.0;
  record_.mujoco_warnings = 0;
  for (const mjWarningStat& warning : data_->warning) record_.mujoco_warnings += warning.number;
  return record_;
}

}  // namespace evodyn
