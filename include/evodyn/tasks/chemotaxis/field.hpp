#pragma once
// The chemical signal of the chemotaxis world (section 3.1): intensity falls off as the
// inverse square of the distance from the patch centre and saturates inside the patch,
//   I(d) = 1 / (1 + (d / r0)^2),
// with r0 chosen so that I spans `decades` orders of magnitude from the centre to the
// farthest corner of the arena (five in the paper). Sensory neurons receive the intensity
// through a transform: linear (gain * I, the paper's literal wording) or logarithmic
// (gain * (1 + log10(I) / decades), 0 at the farthest corner and `gain` at the centre),
// because a linear reading cannot span five decades: far away the left-right difference
// is ~1e-6 of full scale.
#include <string>

namespace evodyn {

struct ChemicalField {
  double source_x = 0.0, source_y = 0.0;
  double core_radius = 1.0;  // r0: where the intensity has fallen to one half
  double decades = 5.0;

  // r0 such that the intensity at `far_distance` is 10^-decades.
  static ChemicalField spanning(double source_x, double source_y, double far_distance, double decades);
  double intensity(double x, double y) const;
};

enum class SensorTransform { Log, Linear };
SensorTransform parse_sensor_transform(const std::string& name);  // "log" or "linear"

struct SensorModel {
  SensorTransform transform = SensorTransform::Log;
  double gain = 1.0;
  double decades = 5.0;
  // The external input of a sensory neuron reading intensity I.
  double input(double intensity) const;
};

}  // namespace evodyn
