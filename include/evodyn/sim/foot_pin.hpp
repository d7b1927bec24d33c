#pragma once
// A foot on the ground is a `connect` equality between the foot body and the world. MuJoCo 2.2.2
// keeps the constraint's switch (eq_active) and its world anchor (eq_data) in the model, so an
// episode that plants feet writes its own private copy of the model.
#include <mujoco/mujoco.h>

namespace evodyn {

// Anchors pin `pin` to the world point where body `foot_body`'s anchor is now and switches the
// pin on. Positions must be current (mj_kinematics after the last step).
void plant_foot(mjModel* private_model, const mjData* data, int pin, int foot_body);
void lift_foot(mjModel* private_model, int pin);
// The world point a pin holds its foot at (x, y, z).
inline const double* pin_anchor(const mjModel* model, int pin) { return model->eq_data + mjNEQDATA * pin + 3; }

}  // namespace evodyn
