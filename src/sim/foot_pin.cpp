#include "evodyn/sim/foot_pin.hpp"

namespace evodyn {

void plant_foot(mjModel* private_model, int pin, const double at[3]) {
  // eq_data[0..2] is the anchor in the foot's frame, [3..5] the world point it is held at.
  mju_copy3(private_model->eq_data + mjNEQDATA * pin + 3, at);
  private_model->eq_active[pin] = 1;
}

void lift_foot(mjModel* private_model, int pin) { private_model->eq_active[pin] = 0; }

}  // namespace evodyn
