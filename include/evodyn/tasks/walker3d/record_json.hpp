#pragma once
// A 3-D walk's record as the reports print it: speed over the walk's duration, angles in degrees.
#include <nlohmann/json.hpp>

#include "evodyn/tasks/walker3d/body.hpp"

namespace evodyn {

nlohmann::json record_json(const Walk3dRecord& record, double duration);

}  // namespace evodyn
