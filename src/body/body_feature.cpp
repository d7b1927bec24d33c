#include "evodyn/body/body_feature.hpp"

#include <cmath>

#include "evodyn/base/number_format.hpp"

namespace evodyn {

std::string feature_value_problem(const BodyFeature& feature, double value) {
  const bool in_range = std::isfinite(value) && (feature.zero_allowed ? value >= 0.0 : value > 0.0);
  if (!in_range)
    return std::string(feature.zero_allowed ? "must be zero or a positive number" : "must be a positive number") +
           ", got " + format_shortest(value);
  if (feature.max && value > *feature.max) return feature.max_meaning + ", got " + format_shortest(value);
  return {};
}

}  // namespace evodyn
