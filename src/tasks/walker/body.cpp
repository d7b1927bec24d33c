#include <algorithm>
#include <cmath>

#include "evodyn/base/error.hpp"
#include "evodyn/sim/divergence.hpp"
#include "evodyn/sim/foot_pin.hpp"
#include "evodyn/sim/support_polygon.hpp"
#include "evodyn/tasks/walker/body.hpp"

namespace evodyn {

FallenStance parse_fallen_stance(const std::string& word) {
  if (word == "hold") return FallenStance::Hold;
  if (word == "slide") return FallenStance::Slide;
  throw Error("fallen stance '" + word + "' is not one of: hold, slide");
}

const char* fallen_stance_name(FallenStance stance) { return stance == FallenStance::Slide ? "slide" : "hold"; }

InsectBody::InsectBody(const mjModel* model, const InsectLayout& layout, double timestep, FallenStance fallen)
    : private_model_(copy_model(model)), layout_(layout), fallen_stance_(fallen) {
  if (timestep > 0) private_model_->opt.timestep = timestep;
  // Pins only record where a foot is planted: the stance is kinematic (see step()), so they
  // must not also act as constraints, whatever the MJCF's flags say. The hip range is a hard stop
  // of the swing (step()), not MuJoCo's soft limit, which at this timestep lets a swinging leg
  // overshoot and spring back.
  private_model_->opt.disableflags |= mjDSBL_EQUALITY;
  for (const LegLayout& leg : layout_.legs) private_model_->jnt_limited[leg.hip_joint] = 0;
  data_ = make_data(private_model_.get());
  const std::size_t legs = layout_.legs.size();
  command_.assign(legs, 0.0);
  down_.assign(legs, 0);
  torso_before_.reserve(layout_.torso_qpos.size());
  torso_after_.reserve(layout_.torso_qpos.size());
  hips_.assign(3 * legs, 0.0);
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
    // The pin switch lives in the model, which mj_resetData leaves alone.
    lift_foot(m, leg.pin);
    down_[i] = 0;
    command_[i] = 0.0;
    d->qpos[leg.hip_qpos] = std::clamp(angles[i], leg.angle_min, leg.angle_max);
  }
  steps_ = 0;
  slid_last_step_ = false;
  refresh_kinematics();
}

void InsectBody::set_foot(int index, bool down) {
  if (foot_down(index) == down) return;
  support_known_ = false;
  mjModel* m = private_model_.get();
  mjData* d = data_.get();
  const LegLayout& leg = layout_.legs[index];
  down_[index] = down;
  d->qvel[leg.hip_dof] = 0.0;
  d->qvel[leg.stretch_dof] = 0.0;
  if (down) {
    double foot[3];
    swinging_foot_position(index, foot);
    plant_foot(m, leg.pin, foot);
  } else {
    // A supporting leg may have been dragged past its range; it swings from inside it.
    lift_foot(m, leg.pin);
    d->qpos[leg.stretch_qpos] = 0.0;
    d->qpos[leg.hip_qpos] = std::clamp(d->qpos[leg.hip_qpos], leg.angle_min, leg.angle_max);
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
  return over_support_polygon(centre_, down_anchors_);
}

// A swinging leg's command drives its own motor, and so does a sliding one's. A stance leg's motor
// is idle: its command is a force on the body along the body's forward axis at the hip,
// thrust_gain per unit command, only inside the leg's range or pushing back into it, and only
// while the body is supported. The forces are summed (with their moment about the body's centre
// of mass, for bodies that may yaw).
void InsectBody::apply_commands(bool supported, bool sliding) {
  const mjModel* m = private_model_.get();
  mjData* d = data_.get();
  const double* forward = d->xaxis + 3 * layout_.forward_joint;
  double force[3] = {0, 0, 0}, torque[3] = {0, 0, 0};
  for (int i = 0; i < leg_count(); ++i) {
    const LegLayout& leg = layout_.legs[i];
    const double command = command_[i];
    if (!down_[i] || sliding) {
      d->ctrl[leg.actuator] = command;
      continue;
    }
    d->ctrl[leg.actuator] = 0.0;
    const double angle = d->qpos[leg.hip_qpos];
    const bool pushes_out = (angle > leg.angle_max && command > 0) || (angle < leg.angle_min && command < 0);
    if (!supported || pushes_out || command == 0.0) continue;
    double thrust[3], arm[3], moment[3];
    mju_scl3(thrust, forward, -leg.thrust_gain * command);
    mju_addTo3(force, thrust);
    mju_sub3(arm, hips_.data() + 3 * i, centre_);
    mju_cross(moment, arm, thrust);
    mju_addTo3(torque, moment);
  }
  mju_zero(d->qfrc_applied, m->nv);
  mj_applyFT(m, d, force, torque, centre_, layout_.torso_body, d->qfrc_applied);
}

// Beer's LeggedAgent caps the body's velocity at its maximum (6), the speed the fitness's ideal
// walker keeps up; Euler integrated the position with the uncapped velocity, so take the excess
// back out of it too.
void InsectBody::cap_forward_speed() {
  mjData* d = data_.get();
  double& velocity = d->qvel[layout_.forward_dof];
  const double excess = velocity - std::clamp(velocity, -layout_.max_speed, layout_.max_speed);
  if (excess == 0.0) return;
  velocity -= excess;
  d->qpos[layout_.forward_qpos] -= dt() * excess;
}

// A stance leg points from its hip to its planted foot: its angle about the hip axis and its
// stretch (length beyond the rest length) follow from where the body has moved.
void InsectBody::follow_planted_feet() {
  const mjModel* m = private_model_.get();
  mjData* d = data_.get();
  const double* torso = d->xmat + 9 * layout_.torso_body;
  for (int i = 0; i < leg_count(); ++i) {
    if (!down_[i]) continue;
    const LegLayout& leg = layout_.legs[i];
    double world[3], local[3], normal[3];
    mju_sub3(world, pin_anchor(m, leg.pin), hips_.data() + 3 * i);
    mju_mulMatTVec(local, torso, world, 3, 3);
    mju_addToScl3(local, leg.axis, -mju_dot3(local, leg.axis));  // into the plane of the swing
    mju_cross(normal, leg.direction, local);
    const double angle = std::atan2(mju_dot3(normal, leg.axis), mju_dot3(leg.direction, local));
    const double stretch = mju_norm3(local) - leg.length;
    d->qvel[leg.hip_dof] = (angle - d->qpos[leg.hip_qpos]) / dt();
    d->qvel[leg.stretch_dof] = (stretch - d->qpos[leg.stretch_qpos]) / dt();
    d->qpos[leg.hip_qpos] = angle;
    d->qpos[leg.stretch_qpos] = stretch;
  }
}

// A stance leg's velocity is the body's motion seen from its foot, which the fall has stopped:
// a leg that starts to slide starts from rest, as a leg that lifts does.
void InsectBody::start_sliding() {
  mjData* d = data_.get();
  for (int i = 0; i < leg_count(); ++i) {
    if (!down_[i]) continue;
    d->qvel[layout_.legs[i].hip_dof] = 0.0;
    d->qvel[layout_.legs[i].stretch_dof] = 0.0;
  }
}

// A sliding leg turned as a swinging one (rest length, stopped at its range): its foot, still
// down, is re-planted where the leg now puts it.
void InsectBody::slide_planted_feet() {
  mjModel* m = private_model_.get();
  for (int i = 0; i < leg_count(); ++i) {
    if (!down_[i]) continue;
    double foot[3];
    swinging_foot_position(i, foot);
    plant_foot(m, layout_.legs[i].pin, foot);
  }
}

void InsectBody::step() {
  mjModel* m = private_model_.get();
  mjData* d = data_.get();
  // A body that is not statically supported has fallen: it does not move and its velocity is
  // zero (its stance legs, tied to their feet, stay put with it, unless their feet slide). The
  // check at the step's start alone would let a fast body end a step with its centre of mass
  // outside the polygon: in the paper's continuous time it falls where it crosses, so the step
  // is cut there (below).
  const bool supported = support_known_ ? support_ : stable();
  const bool sliding = !supported && fallen_stance_ == FallenStance::Slide;
  if (sliding && !slid_last_step_) start_sliding();
  apply_commands(supported, sliding);
  torso_before_.clear();
  for (int q : layout_.torso_qpos) torso_before_.push_back(d->qpos[q]);
  mj_step(m, d);
  if (supported) {
    cap_forward_speed();
  } else {
    for (std::size_t k = 0; k < torso_before_.size(); ++k) d->qpos[layout_.torso_qpos[k]] = torso_before_[k];
    for (int v : layout_.torso_dof) d->qvel[v] = 0.0;
  }
  for (int i = 0; i < leg_count(); ++i)
    if (!down_[i] || sliding) stop_swing_at_range(layout_.legs[i]);
  ++steps_;
  check_divergence(m, d, "insect");
  locate_after_step();
  walked_supported_ = supported && stable();
  if (supported && !walked_supported_) stop_where_support_ends();
  // Slid feet have moved the polygon, so the next step tests it again.
  support_known_ = !sliding;
  support_ = supported;
  slid_last_step_ = sliding;
  if (sliding)
    slide_planted_feet();
  else
    follow_planted_feet();
}

// Torso positions a fraction of the way through the step just taken (0: where it began).
void InsectBody::place_torso_along_step(double fraction) {
  mjData* d = data_.get();
  for (std::size_t k = 0; k < torso_before_.size(); ++k)
    d->qpos[layout_.torso_qpos[k]] = torso_before_[k] + fraction * (torso_after_[k] - torso_before_[k]);
  locate_after_step();
}

// The step began supported and ended outside the polygon: bisect for where the centre of mass
// crossed its edge (to 1/4096 of the step), leave the body there, and zero its velocity.
void InsectBody::stop_where_support_ends() {
  constexpr int kBisections = 12;
  mjData* d = data_.get();
  torso_after_.clear();
  for (int q : layout_.torso_qpos) torso_after_.push_back(d->qpos[q]);
  double inside = 0.0, outside = 1.0;
  for (int k = 0; k < kBisections; ++k) {
    const double middle = 0.5 * (inside + outside);
    place_torso_along_step(middle);
    (stable() ? inside : outside) = middle;
  }
  place_torso_along_step(inside);
  for (int v : layout_.torso_dof) d->qvel[v] = 0.0;
}

// Everything in mjData's world positions waits for the next step's kinematics: nothing on the
// way needs more than the hips and the centre, except an observer that draws the body.
void InsectBody::refresh_kinematics() {
  support_known_ = false;  // the fresh centre may differ from the shifted one in its last bits
  mj_kinematics(private_model_.get(), data_.get());
  mj_comPos(private_model_.get(), data_.get());  // the Jacobian mj_applyFT uses for the thrust
  locate_from_kinematics();
}

void InsectBody::locate_from_kinematics() {
  const mjData* d = data_.get();
  for (int i = 0; i < leg_count(); ++i) mju_copy3(hips_.data() + 3 * i, d->xpos + 3 * layout_.legs[i].leg_body);
  mju_copy3(centre_, d->xipos + 3 * layout_.torso_body);
}

// mjData's positions are still those the step began from; the torso's slides moved everything
// on it (hips and centre alike) by the same displacement.
void InsectBody::locate_after_step() {
  if (!layout_.torso_only_slides) {
    refresh_kinematics();
    return;
  }
  const mjData* d = data_.get();
  double shift[3] = {0, 0, 0};
  for (std::size_t k = 0; k < layout_.torso_joint.size(); ++k)
    mju_addToScl3(shift, d->xaxis + 3 * layout_.torso_joint[k], d->qpos[layout_.torso_qpos[k]] - torso_before_[k]);
  locate_from_kinematics();
  for (int i = 0; i < leg_count(); ++i) mju_addTo3(hips_.data() + 3 * i, shift);
  mju_addTo3(centre_, shift);
}

// Hip + the leg's rest direction turned by its angle about the hip axis, at its rest length.
void InsectBody::swinging_foot_position(int index, double* world) const {
  const mjData* d = data_.get();
  const LegLayout& leg = layout_.legs[index];
  const double angle = d->qpos[leg.hip_qpos];
  double across[3], local[3];
  mju_cross(across, leg.axis, leg.direction);
  mju_scl3(local, leg.direction, leg.length * std::cos(angle));
  mju_addToScl3(local, across, leg.length * std::sin(angle));
  mju_mulMatVec(world, d->xmat + 9 * layout_.torso_body, local, 3, 3);
  mju_addTo3(world, hips_.data() + 3 * index);
}

// A swinging leg keeps its length (only a supporting leg stretches) and stops dead at the ends of
// its range, as Beer's LeggedAgent stops it.
void InsectBody::stop_swing_at_range(const LegLayout& leg) {
  mjData* d = data_.get();
  d->qpos[leg.stretch_qpos] = 0.0;
  d->qvel[leg.stretch_dof] = 0.0;
  double& angle = d->qpos[leg.hip_qpos];
  const double stopped = std::clamp(angle, leg.angle_min, leg.angle_max);
  if (stopped == angle) return;
  angle = stopped;
  d->qvel[leg.hip_dof] = 0.0;
}

}  // namespace evodyn
