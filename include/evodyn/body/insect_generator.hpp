#pragma once
// Varied insect bodies from a template MJCF (mjcf/insect.xml by default): another
// number of legs per side, longer legs, moved hips, other masses, hip ranges,
// velocity decay, or another stance force and swing dynamics.
// Every element that belongs to one leg (its names end in _LABEL: the leg body
// subtree, the motor, the angle sensor, the foot pin, contact excludes...) is
// regenerated for each new leg from the template's L1 (left) or R1 (right)
// element, renamed consistently, so the walker task finds the new legs by name.
#include <map>
#include <optional>
#include <string>

namespace evodyn {

inline constexpr int kMaxLegsPerSide = 5;

// Unset fields keep the template's value.
struct InsectVariation {
  std::optional<int> legs_per_side;     // 1..kMaxLegsPerSide; hips spaced evenly over the template's hip span
  std::optional<double> leg_length;     // hip to foot
  std::optional<double> hip_spacing;    // fore-aft distance between adjacent segments
  std::optional<double> hip_width;      // lateral distance between the left and right hips
  std::optional<double> torso_mass;
  std::optional<double> velocity_decay;  // damping of torso_x: the paper's velocity-decay term
  std::optional<double> foot_mass;
  std::optional<double> hip_range;      // hip angle limit: range [-r, r], radians
  // A leg's dynamics, each as the quantity it sets (the others keep theirs):
  std::optional<double> stance_force;        // force on the body per unit command of a stance leg
                                             // (motor gear = force x leg length)
  std::optional<double> swing_acceleration;  // a swinging leg's angular acceleration at full command
                                             // (hip armature = gear / acceleration)
  std::optional<double> swing_speed;         // its terminal angular speed at full command (hip
                                             // damping = gear / speed); 0: undamped, as in Beer's code
  std::map<int, double> segment_leg_length;  // segment (1 = front) -> its legs' length, over leg_length
};

// Checks the variation's values (bounds: body/insect_features.hpp); Error names the option at fault.
void check_variation(const InsectVariation& variation);

// The varied MJCF text. `source` names the template in errors (e.g. a template
// without leg_L1 or leg_R1, or malformed XML). A template may have legs on one side only (the
// single leg of mjcf/leg.xml); the other side stays without legs.
std::string generate_insect(const std::string& template_xml, const std::string& source,
                            const InsectVariation& variation);

}  // namespace evodyn
