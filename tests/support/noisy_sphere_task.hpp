#pragma once
// A test-only task: squared distance of the parameters to 3, plus noise drawn
// from the evaluation's stream, and a simulated blow-up past a threshold. It
// exercises everything the run machinery relies on without a physics engine.
#include "evodyn/eval/task.hpp"

namespace evodyn::testing {

inline std::vector<ParamSpec> noisy_sphere_parameters(const Config& config) {
  std::vector<ParamSpec> params;
  for (std::int64_t i = 0; i < config.get_int("task.dimensions"); ++i)
    params.push_back({"w[" + std::to_string(i) + "]", ParamKind::Weight});
  return params;
}

class NoisySphereModel final : public TaskModel {
 public:
  explicit NoisySphereModel(const Config& config)
      : noise_(config.get_double("task.noise")),
        diverge_above_(config.get_double("task.diverge_above")),
        params_(noisy_sphere_parameters(config)) {}
  const std::vector<ParamSpec>& parameters() const override { return params_; }
  double worst_error() const override { return 1e6; }
  std::unique_ptr<Episode> start_episode() const override { return std::make_unique<Sphere>(*this); }

 private:
  class Sphere final : public Episode {
   public:
    explicit Sphere(const NoisySphereModel& model) : model_(model) {}
    double evaluate(std::span<const double> params, Rng& rng) override {
      if (params[0] > model_.diverge_above_) throw EpisodeDiverged("parameter 0 too large");
      double error = 0.0;
      for (double p : params) error += (p - 3.0) * (p - 3.0);
      return error + model_.noise_ * rng.uniform();
    }

   private:
    const NoisySphereModel& model_;
  };

  double noise_, diverge_above_;
  std::vector<ParamSpec> params_;
};

inline TaskKind noisy_sphere_kind() {
  return TaskKind{"noisy_sphere", "test-only: noisy squared distance to 3",
                  [](Schema& s) {
                    s.add({"task.dimensions", ValueType::Int, std::int64_t{4}, "Number of parameters", 1, 100});
                    s.add({"task.noise", ValueType::Double, 1.0, "Amplitude of the uniform noise", 0, 1e9});
                    s.add({"task.diverge_above", ValueType::Double, 1e9, "Parameter 0 above this diverges"});
                    s.add({"task.label", ValueType::String, std::string("plain"), "A string key", -1e300, 1e300, {}});
                  },
                  noisy_sphere_parameters,
                  [](const Config& c) -> TaskModelPtr { return std::make_shared<NoisySphereModel>(c); }};
}

}  // namespace evodyn::testing
