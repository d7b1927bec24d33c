#pragma once
// The insect body of section 5 on MuJoCo: legs found by name (see the convention at the top of
// mjcf/insect.xml). MuJoCo integrates the body's translation and the swinging legs; a leg whose
// foot is down is kinematic: it follows its planted foot, and its hip command becomes a thrust on
// the body (the paper: "this resultant torque either causes the leg to swing or generates a force
// on the body"). A planted foot's point is kept in its pin (sim/foot_pin.hpp), whose switch says
// the foot is down; MuJoCo's equality stage is off, so pins add no constraint rows. Static
// stability is enforced by freezing the body while its centre of mass lies outside the polygon
// of the down feet. One InsectBody per episode: it writes its private model.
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
  int leg_body = -1, foot_body = -1, foot_geom = -1, foot_site = -1;
  int hip_joint = -1, hip_qpos = -1, hip_dof = -1;
  int stretch_qpos = -1, stretch_dof = -1;
  int angle_qpos = -1;  // the qpos the angle sensor reads
  int actuator = -1, pin = -1;
  double angle_min = 0.0, angle_max = 0.0;  // hip range, radians
  double length = 0.0;        // hip to foot at rest
  double thrust_gain = 0.0;   // stance force per unit hip command: motor gear / length
  double direction[3] = {};   // hip to foot at angle 0, unit, in the torso's frame
  double axis[3] = {};        // hip axis in the torso's frame
};

// What a fallen body's planted legs do. The paper says only that a fallen insect's velocity drops
// to zero and that it moves only when statically stable; the legs are a choice it leaves open.
enum class FallenStance {
  Hold,   // they stay put with the body, tied to their feet: a fall stops every leg that is down
  Slide,  // their feet slide: each leg turns under its own command as a swinging leg does
};

// The config's and the CLI's words for it, "hold" and "slide"; parsing anything else is an Error.
FallenStance parse_fallen_stance(const std::string& word);
const char* fallen_stance_name(FallenStance stance);

struct InsectLayout {
  int torso_body = -1;
  int forward_joint = -1, forward_qpos = -1, forward_dof = -1;  // torso_x
  std::vector<int> torso_joint, torso_qpos, torso_dof;  // torso_x and the optional torso_y, torso_yaw
  bool torso_only_slides = true;                       // no torso_yaw: the body only translates
  std::vector<LegLayout> legs;              // left side front to back, then right side
  std::vector<std::pair<int, int>> crossbody;       // leg index pairs: same segment, both sides
  std::vector<std::pair<int, int>> intersegmental;  // same side, adjacent segments
  double max_speed = 6.0;  // the body's speed limit along torso_x (custom numeric max_speed)

  // Reads the layout from the names; `source` names the model in errors.
  static InsectLayout from_model(const mjModel* model, const std::string& source);
  std::vector<std::string> labels() const;
};

class InsectBody {
 public:
  // Copies `model` (which it never writes); timestep > 0 overrides the model's (one mj_step
  // per control step either way); `fallen` is what the planted legs do while the body has fallen.
  InsectBody(const mjModel* model, const InsectLayout& layout, double timestep = 0.0,
             FallenStance fallen = FallenStance::Hold);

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
  // Hip command in [-1, 1] (forward - backward). A swinging leg's motor applies it; a stance leg
  // turns it into a thrust on the body (negative pushes forward), none outside its range unless
  // pushing back into it.
  void set_command(int leg, double command) { command_[leg] = command; }
  // One mj_step; the forward speed is capped at the layout's max_speed. A body unsupported when
  // the step begins does not move; one whose centre of mass leaves the support polygon on the way
  // falls there: it stops where it crossed, its velocity zero. While it has fallen, its planted
  // legs hold their angles (FallenStance::Hold) or slide their feet (Slide: each turns as a
  // swinging leg, still down). Throws SimulationDiverged on a MuJoCo instability warning or a
  // non-finite state.
  void step();

  // step() leaves the stance legs' segments (not their feet) where the last step began; an
  // observer that draws or reads them calls this first.
  void refresh_kinematics();

  bool foot_down(int leg) const { return down_[leg] != 0; }
  double leg_angle(int leg) const;
  double body_x() const;
  double body_velocity() const;
  // Whether the body is supported now: one-legged bodies while the foot is down, else
  // while the centre of mass is inside the polygon of the down feet.
  bool stable() const;
  // Whether the last step moved the body supported from its start to its end (it did not fall);
  // before the first step, whether it is supported now. What a walk's falls are counted from.
  bool walked_supported() const { return steps_ == 0 ? stable() : walked_supported_; }

 private:
  void apply_commands(bool supported, bool sliding);
  void cap_forward_speed();
  void place_torso_along_step(double fraction);
  void stop_where_support_ends();
  void locate_from_kinematics();
  void locate_after_step();
  void follow_planted_feet();
  void start_sliding();
  void slide_planted_feet();
  void stop_swing_at_range(const LegLayout& leg);
  void swinging_foot_position(int leg, double* world) const;
  ModelPtr private_model_;  // this body's own copy: it writes eq_active, eq_data, jnt_limited and the equality flag
  DataPtr data_;
  InsectLayout layout_;
  FallenStance fallen_stance_;
  std::vector<double> command_;
  std::vector<std::uint8_t> down_;
  std::vector<double> torso_before_;  // torso positions at the start of a step (capacity reserved)
  std::vector<double> torso_after_;   // and at its end, before a fall cuts it short
  // Where the hips (3 per leg) and the body's centre of mass are now. mj_step leaves mjData's
  // positions where the step began; a body that only translates finds the new places by the
  // torso's displacement, without another pass of MuJoCo's kinematics.
  std::vector<double> hips_;
  double centre_[3] = {0, 0, 0};
  mutable std::vector<const double*> down_anchors_;  // scratch of stable() (capacity reserved)
  long steps_ = 0;
  bool walked_supported_ = false;
  bool slid_last_step_ = false;  // the last step slid the planted feet of a fallen body
  // Support where the last step left the body, which the next step starts from unless a foot, a
  // reset or fresh kinematics changed it: a step ends supported exactly when it began so (a step
  // that would leave the polygon stops inside it), so the polygon is tested once per step.
  bool support_known_ = false;
  bool support_ = false;
};

}  // namespace evodyn
