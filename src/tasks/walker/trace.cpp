// One walk sampled every step: the gait trace the analysis reads, plus every neuron's input,
// state and output.
#include <algorithm>

#include "evodyn/tasks/walker/trace.hpp"

namespace evodyn {

WalkTrace trace_walk(const WalkerModel& model, std::span<const double> params, Rng& rng, bool lesion,
                     double duration, std::span<const double> start_fractions) {
  WalkerEpisode episode(model);
  episode.configure(params);
  if (duration <= 0) duration = model.settings().duration;
  // The genome's body: with body genes, not the model's own.
  const auto& legs = episode.body().layout().legs;
  WalkStart start = model.draw_start(rng, episode.body().layout());
  if (!start_fractions.empty()) {
    if (start_fractions.size() != 1 && start_fractions.size() != legs.size())
      throw Error("walk start: expected 1 or " + std::to_string(legs.size()) + " leg-angle fractions, got " +
                  std::to_string(start_fractions.size()));
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const double f = std::clamp(start_fractions[start_fractions.size() == 1 ? 0 : i], -1.0, 1.0);
      start.angles[i] = f < 0 ? -f * legs[i].angle_min : f * legs[i].angle_max;
    }
  }

  WalkTrace rec;
  rec.sensors = !lesion && model.settings().sensors != SensorCondition::Off;
  const InsectBody& body = episode.body();
  rec.gait.dt = body.dt();
  rec.gait.legs = body.layout().labels();
  for (const auto& label : rec.gait.legs)
    for (int i = 0; i < kLegNeurons; ++i) rec.neuron_names.push_back(label + "." + leg_neuron_name(i));
  const Ctrnn& net = episode.network();
  rec.distance = episode.run(start, rec.sensors, duration, [&] {
    rec.gait.time.push_back(body.time());
    rec.gait.body_x.push_back(body.body_x());
    rec.gait.body_velocity.push_back(body.body_velocity());
    std::vector<std::uint8_t> down(legs.size());
    std::vector<double> angle(legs.size());
    for (int i = 0; i < body.leg_count(); ++i) {
      down[i] = body.foot_down(i);
      angle[i] = body.leg_angle(i);
    }
    rec.gait.foot_down.push_back(std::move(down));
    rec.gait.leg_angle.push_back(std::move(angle));
    rec.inputs.emplace_back(net.inputs().begin(), net.inputs().end());
    rec.states.emplace_back(net.states().begin(), net.states().end());
    rec.outputs.emplace_back(net.outputs().begin(), net.outputs().end());
    rec.gait.stable.push_back(body.walked_supported());
  });
  return rec;
}

}  // namespace evodyn
