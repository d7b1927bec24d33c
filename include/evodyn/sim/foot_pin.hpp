#pragma once
// A foot on the ground is recorded in a `connect` equality between the foot body and the world:
// its switch (eq_active) says the foot is down and its world anchor (eq_data) where. MuJoCo 2.2.2
// keeps both in the model, so an episode that plants feet writes its own private copy of the
// model. Whether the pin also acts as a constraint is the model's equality flag.
#include <mujoco/mujoco.h>

namespace evodyn {

// Anchors pin `pin` (whose anchor is its foot body's origin) at world point `at` and switches
// it on.
void plant_foot(mjModel* private_model, int pin, const double at[3]);
void lift_foot(mjModel* private_model, int pin);
// The world point a pin holds its foot at (x, y, z).
inline const double* pin_anchor(const mjModel* model, int pin) { return model->eq_data + mjNEQDATA * pin + 3; }

}  // namespace evodyn
