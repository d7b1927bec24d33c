// A task of one's own, evolved with evodyn's GA on its thread pool: a two-neuron CTRNN whose
// first neuron should fire at a steady quarter of its maximum rate, from random initial states.
#include <cmath>
#include <cstdio>

#include "evodyn/ctrnn/ctrnn.hpp"
#include "evodyn/eval/evaluator.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"

namespace {

using namespace evodyn;

class QuarterRate final : public TaskModel {
 public:
  const std::vector<ParamSpec>& parameters() const override { return params_; }
  double worst_error() const override { return 1.0; }
  std::unique_ptr<Episode> start_episode() const override { return std::make_unique<Run>(); }

 private:
  // The mutable part, one per worker thread.
  class Run final : public Episode {
   public:
    double evaluate(std::span<const double> p, Rng& rng) override {
      for (int i = 0; i < 2; ++i) {
        net_.set_time_constant(i, p[i]);
        net_.set_threshold(i, p[2 + i]);
        for (int j = 0; j < 2; ++j) net_.set_weight(j, i, p[4 + 2 * i + j]);
      }
      net_.randomize_states(rng, -1, 1);
      double error = 0.0;
      for (int step = 0; step < 500; ++step) {
        net_.step(0.1);
        error += std::pow(net_.output(0) - 0.25, 2) / 500;
      }
      return error;
    }

   private:
    Ctrnn net_{2};
  };

  std::vector<ParamSpec> params_{{"tau0", ParamKind::TimeConstant}, {"tau1", ParamKind::TimeConstant},
                                 {"theta0", ParamKind::Threshold},  {"theta1", ParamKind::Threshold},
                                 {"w00", ParamKind::Weight},        {"w10", ParamKind::Weight},
                                 {"w01", ParamKind::Weight},        {"w11", ParamKind::Weight}};
};

}  // namespace

int main() {
  const auto model = std::make_shared<QuarterRate>();
  GaSettings settings;  // the paper's Appendix settings
  settings.population_size = 100;
  settings.total_trials = 2000;
  settings.mutation_rate = 0.01;
  GeneticAlgorithm ga(settings, Encoding(model->parameters(), 8, KindRanges{}, Grid::GAucsd), 1);
  const auto evaluator = make_evaluator(model, 2);
  std::vector<std::vector<double>> params;
  std::vector<std::uint64_t> seeds;
  for (;;) {
    const std::vector<std::size_t> batch = ga.needs_evaluation();
    params.assign(batch.size(), {});
    seeds.assign(batch.size(), 0);
    for (std::size_t k = 0; k < batch.size(); ++k) {
      params[k] = ga.encoding().decode(ga.population()[batch[k]]);
      seeds[k] = stream_seed(1, static_cast<std::uint64_t>(ga.generation()), batch[k]);
    }
    const BatchResult result = evaluator->evaluate(params, seeds);
    ga.record(batch, result.errors, static_cast<std::int64_t>(result.diverged));
    std::printf("generation %lld: best %.6f, mean %.6f\n", static_cast<long long>(ga.generation()), ga.stats().best,
                ga.stats().mean);
    if (ga.finished()) break;
    ga.advance();
  }
  std::printf("best error %.6f (%s)\n", ga.best_ever().error, ga.stop_reason().c_str());
  return ga.best_ever().error < 0.01 ? 0 : 1;
}
