#include "evodyn/tasks/walker3d/record_json.hpp"

#include <numbers>

namespace evodyn {
namespace {

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace

nlohmann::json record_json(const Walk3dRecord& record, double duration) {
  return {{"distance", record.distance},
          {"speed", record.distance / duration},
          {"sideways", record.sideways},
          {"falls", record.falls},
          {"fallen_time", record.fallen_time},
          {"slip", record.slip},
          {"max_roll_degrees", degrees(record.max_roll)},
          {"max_pitch_degrees", degrees(record.max_pitch)},
          {"heading_drift_degrees", degrees(record.heading_drift)},
          {"mujoco_warnings", record.mujoco_warnings}};
}

}  // namespace evodyn
