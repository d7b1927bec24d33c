#include "evodyn/sim/foot_pin.hpp"

namespace evodyn {

void plant_foot(mjModel* private_model, const mjData* data, int pin, int foot_body) {
  // eq_data[0..2] is the anchor in the foot's frame, [3..5] the world point it is held at.
  double* eq = private_model->eq_data + mjNEQDATA * pin;
  mju_rotVecMat(eq + 3, eq, data->xmat + 9 * foot_body);
  mju_addTo3(eq + 3, data->xpos + 3 * foot_body);
  private_model->eq_active[pin] = 1;
}

void lift_foot(mjModel* private_model, int pin) { private_model->eq_active[pin] = 0; }

}  // namespace evodyn
