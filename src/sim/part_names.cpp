#include "evodyn/sim/part_names.hpp"

#include <cmath>
#include <limits>

#include "evodyn/base/error.hpp"
#include "evodyn/sim/mujoco_model.hpp"

namespace evodyn {

int PartNames::require(mjtObj type, const std::string& name, const char* what) const {
  const int id = mj_name2id(model_, type, name.c_str());
  if (id < 0)
    throw Error(source_ + ": missing " + what + " '" + name + "' (see the naming convention in " + convention_ + ")");
  return id;
}

void PartNames::check(bool ok, const std::string& name, const std::string& problem) const {
  if (!ok) throw Error(source_ + ": " + name + ": " + problem);
}

double PartNames::numeric(const char* name) const {
  const double value = custom_numeric(model_, name, std::numeric_limits<double>::quiet_NaN());
  check(std::isfinite(value), name, "missing custom numeric (see the naming convention in " + convention_ + ")");
  return value;
}

}  // namespace evodyn
