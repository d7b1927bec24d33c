// Which build this is, for `evodyn --version` and result.json: results are bit-identical only
// within one build, so users cite all three.
#include "command.hpp"
#include "evodyn/base/build_info.hpp"
#include "evodyn/sim/mujoco_model.hpp"

namespace evodyn::cli {

std::string version_text() {
  return std::string("evodyn ") + evodyn_version() + " (commit " + evodyn_commit() + "), MuJoCo " + mujoco_version();
}

nlohmann::json build_identity() {
  return {{"evodyn", evodyn_version()}, {"commit", evodyn_commit()}, {"mujoco", mujoco_version()}};
}

}  // namespace evodyn::cli
