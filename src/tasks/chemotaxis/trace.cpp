#include <numbers>

#include "evodyn/tasks/chemotaxis/trace.hpp"

namespace evodyn {

ChemotaxisTrace trace_chemotaxis_trial(ChemotaxisEpisode& episode, const ChemotaxisStart& start, Rng& rng, int steps) {
  ChemotaxisAgent& agent = episode.agent();
  std::vector<double> states(agent.layout().neurons);
  episode.model().draw_states(rng, states);
  agent.reset(start, states);
  ChemotaxisTrace trace;
  trace.dt = agent.dt();
  const auto sensors = agent.layout().sensor_neurons.size();
  for (int s = 1; s <= steps; ++s) {
    agent.step();
    trace.time.push_back(s * trace.dt);
    trace.x.push_back(agent.x());
    trace.y.push_back(agent.y());
    trace.heading.push_back(agent.heading());
    trace.turn_rate.push_back(agent.turn_rate());
    trace.distance.push_back(agent.distance_to_patch());
    std::vector<double> intensity(sensors);
    for (std::size_t k = 0; k < sensors; ++k) intensity[k] = agent.sensor_intensity(static_cast<int>(k));
    trace.intensity.push_back(std::move(intensity));
    const auto y = agent.network().states(), o = agent.network().outputs();
    trace.state.emplace_back(y.begin(), y.end());
    trace.output.emplace_back(o.begin(), o.end());
  }
  agent.check_finite();
  return trace;
}

std::vector<ChemotaxisStart> play_starts(const ChemotaxisModel& model,
                                             const std::vector<std::vector<double>>& explicit_starts,
                                             int random_count, std::uint64_t seed) {
  std::vector<ChemotaxisStart> starts;
  for (const auto& s : explicit_starts) {
    if (s.size() != 3) throw Error("--start: expected X,Y,HEADING (px, px, degrees)");
    starts.push_back({s[0], s[1], s[2] * std::numbers::pi / 180.0});
  }
  if (!starts.empty()) return starts;
  if (random_count > 0) {
    Rng rng(stream_seed(seed, 0, 0));
    for (int k = 0; k < random_count; ++k) starts.push_back(model.random_start(rng));
    return starts;
  }
  return model.starts();
}

Rng play_rng(std::uint64_t seed, std::size_t trial) { return Rng(stream_seed(seed, 1, trial)); }

}  // namespace evodyn
