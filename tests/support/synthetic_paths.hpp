#pragma once
// Chemotaxis traces drawn by hand (positions, headings, turn rates) for the behaviour
// classifiers: each shape stands for one class, or sits just on one side of a class boundary.
#include <cmath>
#include <vector>

#include "evodyn/tasks/chemotaxis/trace.hpp"

namespace evodyn::testing {

// A trace through the given positions, one step of 0.1 apart; heading 0, no turning.
inline ChemotaxisTrace path_trace(const std::vector<double>& x, const std::vector<double>& y) {
  ChemotaxisTrace t;
  for (std::size_t i = 0; i < x.size(); ++i) {
    t.time.push_back(0.1 * static_cast<double>(i + 1));
    t.x.push_back(x[i]);
    t.y.push_back(y[i]);
    t.distance.push_back(std::hypot(x[i], y[i]));
    t.heading.push_back(0.0);
    t.turn_rate.push_back(0.0);
  }
  return t;
}

inline ChemotaxisTrace circle_trace(double cx, double cy, double radius, double speed, int steps) {
  std::vector<double> x, y;
  for (int i = 0; i < steps; ++i) {
    const double a = speed * 0.1 * i / radius;
    x.push_back(cx + radius * std::cos(a));
    y.push_back(cy + radius * std::sin(a));
  }
  return path_trace(x, y);
}

// The evolution arena's geometry, patch at the origin.
inline ChemotaxisArena test_arena() {
  ChemotaxisArena a;
  a.half_width = 217.5;
  a.body_radius = 5;
  a.patch_radius = 10;
  return a;
}

}  // namespace evodyn::testing
