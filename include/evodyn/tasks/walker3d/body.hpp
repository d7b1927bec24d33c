#pragma once
// The physical 3-D insect (mjcf/insect3d.xml, naming convention at its top): a torso on a free
// joint under gravity, standing on six feet on a floor with friction. The planar insect's foot
// states and hip commands drive it unchanged: a hip motor swings its leg and, with the foot down,
// pushes the body through the foot's friction; a foot is lowered or raised by its lift servo.
// Nothing is decreed: the body stands, slips and falls by physics. A fall is the belly touching
// the floor. One Insect3dBody per episode: it owns its mjData and never writes the model.
#include <span>
#include <string>
#include <vector>

#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/tasks/walker/leg_labels.hpp"

namespace evodyn {

// MuJoCo ids and addresses of one leg of the 3-D insect, found from its label.
struct Leg3dLayout {
  LegLabel name;
  int hip_qpos = -1;
  double angle_min = 0.0, angle_max = 0.0;  // hip range, radians
  int swing = -1;       // motor on the hip
  int lift_qpos = -1;   // the foot's vertical slide
  int lift = -1;        // position servo on it
  int foot_geom = -1;
  int stretch_qpos = -1;  // the passive radial slide, -1 when the body has none
};

struct Insect3dLayout {
  int torso_body = -1;
  int torso_qpos = -1;  // the free joint's: position (3), then quaternion (4)
  int belly_geom = -1;
  std::vector<Leg3dLayout> legs;        // left side front to back, then right side
  LegNeighbours neighbours;
  double max_speed = 6.0;          // the fitness's ideal speed (custom numeric max_speed)
  double foot_down_threshold = 0.5;
  double foot_down_target = 0.0;   // lift servo targets (custom numerics), a down target below the floor
  double foot_up_target = 0.0;

  // Reads the layout from the names; `source` names the model in errors.
  static Insect3dLayout from_model(const mjModel* model, const std::string& source);
  std::vector<std::string> labels() const;
};

// The torso's attitude, radians: roll, pitch and yaw (z-y-x).
struct Attitude {
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
};

// What one walk did, for the reports and the tests.
struct Walk3dRecord {
  int falls = 0;               // times the belly came down on the floor
  double fallen_time = 0.0;    // time units with the belly on the floor
  double max_roll = 0.0;       // radians, largest magnitude during the walk
  double max_pitch = 0.0;
  double heading_drift = 0.0;  // radians, the heading at the end minus the start heading
  double slip = 0.0;           // path of the feet on the floor over the body's path meanwhile
  double sideways = 0.0;       // displacement across the start heading
  double distance = 0.0;       // displacement along the start heading
  // MuJoCo warnings raised during the walk (a full contact or constraint buffer, bad
  // accelerations, ...): counted here, never printed.
  int mujoco_warnings = 0;
};

class Insect3dBody {
 public:
  // `model` outlives the body and is never written. One step() is `control_step` time units,
  // which the caller makes a whole number of the model's mj_steps (Walker3dModel checks it).
  // A foot the controller lifts stays down until every foot it holds down has touched the floor
  // for `min_double_stance` time units (0: at once), its hip idle until the foot lifts.
  Insect3dBody(const mjModel* model, const Insect3dLayout& layout, double control_step, double min_double_stance);

  const Insect3dLayout& layout() const { return layout_; }
  int leg_count() const { return static_cast<int>(layout_.legs.size()); }
  const mjModel* model() const { return model_; }
  const mjData* data() const { return data_.get(); }
  double dt() const { return control_step_; }
  double time() const { return static_cast<double>(steps_) * control_step_; }

  // The body as the MJCF places it, its hips at `angles` (radians, clamped into range), every foot
  // down and touching the floor; it then settles for `settle` time units under zero hip commands,
  // and the walk's record, clock and start heading begin there.
  void reset(std::span<const double> angles, double settle);
  void set_foot(int leg, bool down) { wanted_down_[leg] = down; }
  void set_command(int leg, double command);
  // One control step. Throws SimulationDiverged when MuJoCo flags an instability.
  void step();

  bool foot_down(int leg) const { return down_[leg] != 0; }
  bool fallen() const { return belly_touching_; }
  double leg_angle(int leg) const;
  // Displacement from the start along the start heading, and across it.
  double distance() const;
  double sideways() const;
  double height() const { return data_->qpos[layout_.torso_qpos + 2]; }
  Attitude attitude() const;
  const Walk3dRecord& record();

 private:
  void read_contacts();
  void apply_switch_rule();
  void physics_step();
  void note_attitude();

  const mjModel* model_;
  DataPtr data_;
  Insect3dLayout layout_;
  double control_step_;
  int substeps_;
  double min_double_stance_;
  std::vector<double> command_;  // the hip commands, applied by the switch rule
  std::vector<std::uint8_t> wanted_down_, down_, touching_;
  std::vector<std::uint8_t> touching_now_;  // scratch of read_contacts
  std::vector<double> touch_time_;   // how long each foot has been on the floor
  std::vector<double> foot_before_;  // foot positions (x, y) where the last mj_step began
  double body_before_[2] = {0, 0};   // and the torso's
  bool belly_touching_ = false;
  long steps_ = 0;
  double start_[2] = {0, 0};
  double start_heading_ = 0.0;
  double foot_path_ = 0.0, body_path_ = 0.0;
  Walk3dRecord record_;
};

}  // namespace evodyn
