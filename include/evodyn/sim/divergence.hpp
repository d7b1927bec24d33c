#pragma once
// The one divergence check of every MuJoCo episode. MuJoCo resets a diverged simulation on its
// own and carries on (d->time back to 0), so an episode must look for itself.
#include <mujoco/mujoco.h>

#include <string>

#include "evodyn/eval/task.hpp"

namespace evodyn {

class SimulationDiverged : public EpisodeDiverged {
 public:
  using EpisodeDiverged::EpisodeDiverged;
};

// Throws SimulationDiverged naming `what` when MuJoCo flagged bad accelerations, velocities or
// positions, or the state is no longer finite.
void check_divergence(const mjModel* model, const mjData* data, const std::string& what);

}  // namespace evodyn
