#include "evodyn/sim/divergence.hpp"

#include <cmath>

namespace evodyn {

void check_divergence(const mjModel* model, const mjData* data, const std::string& what) {
  const int flagged = data->warning[mjWARN_BADQACC].number + data->warning[mjWARN_BADQVEL].number +
                      data->warning[mjWARN_BADQPOS].number;
  double sum = 0.0;  // NaN or infinity anywhere makes the sum non-finite
  for (int i = 0; i < model->nq; ++i) sum += data->qpos[i];
  for (int i = 0; i < model->nv; ++i) sum += data->qvel[i];
  if (flagged > 0 || !std::isfinite(sum))
    throw SimulationDiverged(what + ": simulation diverged");
}

}  // namespace evodyn
