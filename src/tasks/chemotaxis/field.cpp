#include "evodyn/tasks/chemotaxis/field.hpp"

#include <cmath>

#include "evodyn/base/error.hpp"

namespace evodyn {

ChemicalField ChemicalField::spanning(double source_x, double source_y, double far_distance, double decades) {
  ChemicalField field;
  field.source_x = source_x;
  field.source_y = source_y;
  field.decades = decades;
  // 1 / (1 + (D / r0)^2) = 10^-decades  =>  r0 = D / sqrt(10^decades - 1)
  field.core_radius = far_distance / std::sqrt(std::pow(10.0, decades) - 1.0);
  return field;
}

double ChemicalField::intensity(double x, double y) const {
  const double dx = (x - source_x) / core_radius, dy = (y - source_y) / core_radius;
  return 1.0 / (1.0 + dx * dx + dy * dy);
}

SensorTransform parse_sensor_transform(const std::string& name) {
  if (name == "log") return SensorTransform::Log;
  if (name == "linear") return SensorTransform::Linear;
  throw Error("task.sensor_transform: '" + name + "' is not one of: log, linear");
}

double SensorModel::input(double intensity) const {
  if (transform == SensorTransform::Linear) return gain * intensity;
  return gain * (1.0 + std::log10(intensity) / decades);
}

}  // namespace evodyn
