#include <algorithm>
#include <cmath>

#include "evodyn/analysis/chemotaxis_behavior.hpp"

namespace evodyn {
namespace {

MotorLevel level_of(const std::vector<double>& v) {
  MotorLevel m;
  m.min = *std::min_element(v.begin(), v.end());
  m.max = *std::max_element(v.begin(), v.end());
  double sum = 0.0, active = 0.0;
  for (double x : v) {
    sum += x;
    active += x > 0.5;
  }
  m.mean = sum / static_cast<double>(v.size());
  m.active_fraction = active / static_cast<double>(v.size());
  return m;
}

// Mean interval between upward crossings of the mid-level, 0 if fewer than three.
double crossing_period(const std::vector<double>& v, double dt) {
  const double mid = 0.5 * (*std::min_element(v.begin(), v.end()) + *std::max_element(v.begin(), v.end()));
  std::vector<double> times;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i - 1] < mid && v[i] >= mid) times.push_back((static_cast<double>(i - 1) + (mid - v[i - 1]) / (v[i] - v[i - 1])) * dt);
  if (times.size() < 3) return 0.0;
  return (times.back() - times.front()) / static_cast<double>(times.size() - 1);
}

}  // namespace

ClampResult clamp_network(Ctrnn network, std::span<const int> sensor_neurons, std::span<const double> inputs,
                          int motor_left, int motor_right, std::span<const double> initial_states, double dt,
                          const ClampOptions& options) {
  for (int i = 0; i < network.size(); ++i) {
    network.set_input(i, 0.0);
    network.set_state(i, initial_states[i]);
  }
  for (std::size_t k = 0; k < sensor_neurons.size(); ++k) network.set_input(sensor_neurons[k], inputs[k]);
  const auto transient = static_cast<long>(std::lround(options.transient / dt));
  const auto window = std::max(2L, static_cast<long>(std::lround(options.window / dt)));
  for (long s = 0; s < transient; ++s) network.step(dt);
  std::vector<double> left(window), right(window);
  for (long s = 0; s < window; ++s) {
    network.step(dt);
    left[s] = network.output(motor_left);
    right[s] = network.output(motor_right);
  }
  ClampResult r;
  r.left = level_of(left);
  r.right = level_of(right);
  const double left_range = r.left.max - r.left.min, right_range = r.right.max - r.right.min;
  if (std::max(left_range, right_range) < options.tolerance) {
    r.mode = "settled";
    return r;
  }
  r.period = crossing_period(left_range >= right_range ? left : right, dt);
  r.mode = r.period > 0 ? "oscillating" : "unsettled";
  return r;
}

}  // namespace evodyn
