#include "evodyn/sim/build_identity.hpp"

#include "evodyn/base/build_info.hpp"
#include "evodyn/sim/mujoco_model.hpp"

namespace evodyn {

std::string version_text() {
  return std::string("evodyn ") + evodyn_version() + " (commit " + evodyn_commit() + "), MuJoCo " + mujoco_version();
}

nlohmann::json build_identity() {
  return {{"evodyn", evodyn_version()}, {"commit", evodyn_commit()}, {"mujoco", mujoco_version()}};
}

}  // namespace evodyn
