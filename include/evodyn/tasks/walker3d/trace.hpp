#pragma once
// One walk of a walker3d genome, sampled every control step: the gait as the planar analysis
// reads it (body_x: the distance along the start heading; stable: the belly off the floor), and
// the torso's pose.
#include <span>
#include <vector>

#include "evodyn/tasks/walker/trace.hpp"
#include "evodyn/tasks/walker3d/task.hpp"

namespace evodyn {

struct Walk3dTrace {
  GaitTrace gait;
  std::vector<double> sideways, height, roll, pitch, yaw;  // one entry per sample
  bool sensors = true;
  Walk3dRecord record;
};

// Plays a genome of a walker3d model for `duration` (0: the model's) from a start drawn from
// rng, as trial 0 draws it; lesion removes the sensor.
Walk3dTrace trace_walk3d(const Walker3dModel& model, std::span<const double> params, Rng& rng, bool lesion,
                         double duration);

}  // namespace evodyn
