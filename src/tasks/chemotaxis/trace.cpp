#include "evodyn/tasks/chemotaxis_analysis.hpp"

namespace evodyn {

ChemotaxisTrace record_chemotaxis_trial(ChemotaxisTask& task, const ChemotaxisStart& start, Rng& rng, int steps) {
  ChemotaxisAgent& agent = task.agent();
  std::vector<double> states(agent.layout().neurons);
  task.draw_states(rng, states);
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

}  // namespace evodyn
