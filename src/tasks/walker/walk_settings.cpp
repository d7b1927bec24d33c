#include "evodyn/tasks/walker/walk_settings.hpp"

#include <limits>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

SensorCondition parse_sensors(const std::string& text) {
  if (text == "off") return SensorCondition::Off;
  if (text == "mixed") return SensorCondition::Mixed;
  return SensorCondition::On;
}

}  // namespace

void declare_walk_keys(Schema& s) {
  using T = ValueType;
  constexpr double inf = std::numeric_limits<double>::infinity();
  s.add({"task.sensors", T::String, std::string("on"),
         "Leg-angle sensor: on (reflexive), off (central pattern generator: input forced to zero), "
         "mixed (error averaged with and without)", -inf, inf, {"on", "off", "mixed"}});
  s.add({"task.trials", T::Int, std::int64_t{1}, "Random starts (leg angles, neuron states) per evaluation", 1, 1000});
  s.add({"task.duration", T::Double, 220.0, "Time units per trial (the fitness's fixed time)", 0.1, 1e6});
  s.add({"task.start_angle_fraction", T::Double, 1.0, "Start leg angles uniform in this fraction of the hip range", 0, 1});
  s.add({"task.neuron_state_range", T::DoubleList, std::vector<double>{-1.0, 1.0}, "Initial neuron states uniform in [lo, hi]"});
  s.add({"task.angle_input_scale", T::Double, 1.0,
         "Angle sensor reading per radian of hip angle, before the weight w_s (1: radians; Beer's LeggedAgent "
         "reads 5 at the limit pi/6, 9.5493)",
         1e-3, 1e3});
}

WalkSettings WalkSettings::from_config(const Config& config) {
  WalkSettings s;
  s.sensors = parse_sensors(config.get_string("task.sensors"));
  s.trials = static_cast<int>(config.get_int("task.trials"));
  s.duration = config.get_double("task.duration");
  s.start_angle_fraction = config.get_double("task.start_angle_fraction");
  const auto& range = config.get_list("task.neuron_state_range");
  if (range.size() != 2 || !(range[0] <= range[1]))
    throw Error(config.source() + ": task.neuron_state_range: must be [lo, hi] with lo <= hi");
  s.state_range = {range[0], range[1]};
  s.angle_input_scale = config.get_double("task.angle_input_scale");
  return s;
}

WalkStart draw_walk_start(Rng& rng, const WalkSettings& settings, std::span<const Interval> hip_ranges, int neurons) {
  WalkStart start;
  const double f = settings.start_angle_fraction;
  for (const Interval& range : hip_ranges) start.angles.push_back(rng.uniform(f * range.lo, f * range.hi));
  for (int i = 0; i < neurons; ++i) start.states.push_back(rng.uniform(settings.state_range.lo, settings.state_range.hi));
  return start;
}

}  // namespace evodyn
