// evodyn analyze clamp: hold a chemotaxis network's sensory inputs fixed and report
// whether its motor outputs settle or oscillate (section 3.2). Values are chemical
// intensities (1 at the patch centre, 10^-decades at the far corner), read through the
// genome's sensor transform; a single-sensor network reads --left.
#include <cmath>
#include <iomanip>
#include <iostream>

#include "command.hpp"
#include "evodyn/analysis/chemotaxis_behavior.hpp"

namespace evodyn::cli {
namespace {

nlohmann::json level_json(const MotorLevel& m) {
  return {{"mean", m.mean}, {"min", m.min}, {"max", m.max}, {"active_fraction", m.active_fraction}};
}

}  // namespace

Command analyze_clamp_command() {
  return {"analyze clamp", "Chemotaxis: motor dynamics with the sensory inputs clamped (settle or oscillate)", [](CLI::App& app) {
  struct Options {
    GenomeOptions genome;
    double left = 1e-3, right = 1e-3;
    bool sweep = false, json = false;
    std::uint64_t seed = 1;
    ClampOptions clamp;
  };
  auto o = std::make_shared<Options>();
  o->genome.add_to(app, "Read the sensors through another MJCF world (sets task.model)");
  auto* left = app.add_option("--left", o->left, "Intensity at the left sensor (or the single sensor), in (0, 1]");
  auto* right = app.add_option("--right", o->right, "Intensity at the right sensor, in (0, 1]");
  auto* sweep = app.add_flag("--sweep", o->sweep, "A grid of intensities 1e-5 .. 1, one decade apart, on each sensor");
  sweep->excludes(left)->excludes(right);
  app.add_option("--seed", o->seed, "Seed of the initial neuron states");
  app.add_option("--transient", o->clamp.transient, "Time units discarded before judging");
  app.add_option("--window", o->clamp.window, "Time units judged");
  app.add_flag("--json", o->json, "Print JSON");
  return CommandRun([o] {
    GenomeRecord genome = o->genome.read();
    if (genome.config.task_name() != "chemotaxis") throw Error(o->genome.path + ": not a chemotaxis genome");
    o->genome.apply_overrides(genome.config);
    const ChemotaxisModel model(genome.config);
    ChemotaxisAgent agent(model);
    agent.set_parameters(genome.parameters);
    const ChemotaxisLayout& layout = model.layout();
    const std::size_t sensors = layout.sensor_neurons.size();

    std::vector<std::vector<double>> cases;
    if (o->sweep) {
      const double decades = model.field().decades;
      std::vector<double> grid;
      for (double e = -std::floor(decades); e <= 0; e += 1) grid.push_back(std::pow(10.0, e));
      for (double l : grid) {
        if (sensors == 1) cases.push_back({l});
        else
          for (double r : grid) cases.push_back({l, r});
      }
    } else {
      cases.push_back(sensors == 1 ? std::vector<double>{o->left} : std::vector<double>{o->left, o->right});
    }
    Rng rng(o->seed);
    std::vector<double> states(layout.neurons);
    model.draw_states(rng, states);
    nlohmann::json rows = nlohmann::json::array();
    if (!o->json)
      std::cout << (sensors == 1 ? "intensity" : "left      right   ")
                << "   mode         period   motor_L mean [min, max] on   motor_R mean [min, max] on\n";
    for (const auto& intensities : cases) {
      std::vector<double> inputs;
      for (double i : intensities) {
        if (!(i > 0 && i <= 1)) throw Error("analyze clamp: intensities must be in (0, 1]");
        inputs.push_back(model.sensor_model().input(i));
      }
      const ClampResult r = clamp_network(agent.network(), layout.sensor_neurons, inputs, layout.motor_left,
                                          layout.motor_right, states, agent.dt(), o->clamp);
      rows.push_back({{"intensity", intensities}, {"input", inputs}, {"mode", r.mode}, {"period", r.period},
                      {"motor_left", level_json(r.left)}, {"motor_right", level_json(r.right)}});
      if (o->json) continue;
      std::cout << std::scientific << std::setprecision(0);
      for (double i : intensities) std::cout << std::setw(8) << i << " ";
      std::cout << std::fixed << std::setprecision(3) << "  " << std::left << std::setw(12) << r.mode << std::right
                << std::setw(7) << r.period;
      for (const MotorLevel* m : {&r.left, &r.right})
        std::cout << "   " << m->mean << " [" << m->min << ", " << m->max << "] " << std::setprecision(2)
                  << m->active_fraction << std::setprecision(3);
      std::cout << "\n";
    }
    if (o->json) std::cout << nlohmann::json{{"clamps", rows}}.dump(2) << "\n";
    return 0;
  });
}};
}

}  // namespace evodyn::cli
