#pragma once
// A test-only task: squared distance of the parameters to 3, plus noise drawn
// from the evaluation's stream, and a simulated blow-up past a threshold. It
// exercises everything the run machinery relies on without a physics engine.
#include "evodyn/task.hpp"

namespace evodyn::testing {

class NoisySphereTask final : public Task {
 public:
  explicit NoisySphereTask(const Config& config)
      : noise_(config.get_double("task.noise")), diverge_above_(config.get_double("task.diverge_above")) {
    for (std::int64_t i = 0; i < config.get_int("task.dimensions"); ++i)
      params_.push_back({"w[" + std::to_string(i) + "]", ParamKind::Weight});
  }
  const std::vector<ParamSpec>& parameters() const override { return params_; }
  double evaluate(std::span<const double> params, Rng& rng) override {
    if (params[0] > diverge_above_) throw SimulationDiverged("parameter 0 too large");
    double error = 0.0;
    for (double p : params) error += (p - 3.0) * (p - 3.0);
    return error + noise_ * rng.uniform();
  }
  double worst_fitness() const override { return 1e6; }

 private:
  double noise_, diverge_above_;
  std::vector<ParamSpec> params_;
};

inline const TaskRegistrar noisy_sphere_registrar{TaskKind{
    "noisy_sphere", "test-only: noisy squared distance to 3",
    [](Schema& s) {
      s.add({"task.dimensions", ValueType::Int, std::int64_t{4}, "Number of parameters", 1, 100});
      s.add({"task.noise", ValueType::Double, 1.0, "Amplitude of the uniform noise", 0, 1e9});
      s.add({"task.diverge_above", ValueType::Double, 1e9, "Parameter 0 above this diverges"});
      s.add({"task.label", ValueType::String, std::string("plain"), "A string key", -1e300, 1e300, {}});
    },
    [](const Config& c) { return std::make_unique<NoisySphereTask>(c); }}};

}  // namespace evodyn::testing
