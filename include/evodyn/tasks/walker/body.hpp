#pragma once
// The insect body of section 5 on MuJoCo: legs found by name (see the convention at
// the top of mjcf/insect.xml), feet as equality pins (sim/foot_pin.hpp) toggled in the
// body's private copy of the model, and static stability enforced by freezing the body
// while its centre of mass lies outside the polygon of the down feet. One InsectBody per
// episode: it writes its private model.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "evodyn/sim/mujoco_model.hpp"

namespace evodyn {

// MuJoCo ids and addresses of one leg, found from its LABEL (L1, R2, ...).
struct LegLayout {
  std::string label;
  char side = 'L';    // 'L' or 'R'
  int segment = 1;    // counted from the front
  int foot_body = -1, foot_geom = -1, foot_site = -1;
  int hip_joint = -1, hip_qpos = -1, hip_dof = -1;
  int stretch_qpos = -1, stretch_dof = -1;
  int angle_qpos = -1;  // the qpos the angle sensor reads
  int actuator = -1, pin = -1;
  double angle_min = 0.0, angle_max = 0.0;  // hip range, radians
};

struct InsectLayout {
  int torso_body = -1;
  int forward_qpos = -1, forward_dof = -1;  // torso_x
  std::vector<int> torso_qpos, torso_dof;   // torso_x and the optional torso_y, torso_yaw
  std::vector<LegLayout> legs;              // left side front to back, then right side
  std::vector<std::pair<int, int>> crossbody;       // leg index pairs: same segment, both sides
  std::vector<std::pair<int, int>> intersegmental;  // same side, adjacent segments

  // Reads the layout from the names; `source` names the model in errors.
  static InsectLayout from_model(const mjModel* model, const std::string& source);
  std::vector<std::string> labels() const;
};

class InsectBody {
 public:
  // Copies `model` (which it never writes); timestep > 0 overrides the model's (one mj_step
  // per control step either way).
  InsectBody(const mjModel* model, const InsectLayout& layout, double timestep = 0.0);

  const InsectLayout& layout() const { return layout_; }
  int leg_count() const { return static_cast<int>(layout_.legs.size()); }
  // The private model, whose pins and hip limits follow the feet.
  const mjModel* model() const { return private_model_.get(); }
  const mjData* data() const { return data_.get(); }
  double dt() const;
  double time() const { return static_cast<double>(steps_) * dt(); }

  // Body at rest at its start, every foot up, leg i at angles[i] (radians, clamped into range).
  void reset(std::span<const double> angles);
  // Puts a foot down (pinned where it is) or lifts it; no-op if unchanged.
  void set_foot(int leg, bool down);
  // Hip command in [-1, 1] (forward - backward); a stance leg outside its range exerts none.
  void set_command(int leg, double command) { command_[leg] = command; }
  // One mj_step. Throws SimulationDiverged on a MuJoCo instability warning or a non-finite state.
  void step();

  bool foot_down(int leg) const { return down_[leg] != 0; }
  double leg_angle(int leg) const;
  double body_x() const;
  double body_velocity() const;
  // Whether the body is supported now: one-legged bodies while the foot is down, else
  // while the centre of mass is inside the polygon of the down feet.
  bool stable() const;

 private:
  void apply_commands();
  void freeze_supported_parts();
  void restore_frozen_parts();
  ModelPtr private_model_;  // this body's own copy: it writes eq_active, eq_data and jnt_limited
  DataPtr data_;
  InsectLayout layout_;
  std::vector<double> command_;
  std::vector<std::uint8_t> down_;
  std::vector<int> frozen_qpos_, frozen_dof_;  // filled while unstable (capacity reserved)
  std::vector<double> frozen_values_;
  mutable std::vector<const double*> down_anchors_;  // scratch of stable() (capacity reserved)
  long steps_ = 0;
};

}  // namespace evodyn
