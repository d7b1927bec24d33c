// Evaluations per second of a CPU-bound synthetic task (a 6-neuron CTRNN run for
// 1000 Euler steps from random states) with 1 and 2 evaluation threads; the cost of compiling
// a body and of starting an episode of a loaded model.
#include <benchmark/benchmark.h>

#include "evodyn/ctrnn/ctrnn.hpp"
#include "evodyn/eval/evaluator.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/tasks/task_list.hpp"

namespace {

class CtrnnRollout final : public evodyn::Episode {
 public:
  CtrnnRollout() : net_(6) {}
  double evaluate(std::span<const double> p, evodyn::Rng& rng) override {
    for (int i = 0; i < 6; ++i) {
      net_.set_threshold(i, p[i] / 4);
      for (int j = 0; j < 6; ++j) net_.set_weight(j, i, p[6 + 6 * i + j]);
    }
    net_.randomize_states(rng, -1, 1);
    double error = 0;
    for (int k = 0; k < 1000; ++k) {
      net_.step(0.1);
      error += net_.output(0);
    }
    return error;
  }

 private:
  evodyn::Ctrnn net_;
};

class CtrnnRolloutModel final : public evodyn::TaskModel {
 public:
  CtrnnRolloutModel() {
    for (int i = 0; i < 6 + 36; ++i) params_.push_back({"p" + std::to_string(i), evodyn::ParamKind::Weight});
  }
  const std::vector<evodyn::ParamSpec>& parameters() const override { return params_; }
  double worst_error() const override { return 1e9; }
  std::unique_ptr<evodyn::Episode> start_episode() const override { return std::make_unique<CtrnnRollout>(); }

 private:
  std::vector<evodyn::ParamSpec> params_;
};

void BM_EvaluatorBatch(benchmark::State& state) {
  const auto evaluator = evodyn::make_evaluator(std::make_shared<CtrnnRolloutModel>(),
                                                static_cast<int>(state.range(0)));
  evodyn::Rng rng(3);
  std::vector<std::vector<double>> params(500, std::vector<double>(42));
  std::vector<std::uint64_t> seeds(500);
  for (std::size_t i = 0; i < params.size(); ++i) {
    for (double& x : params[i]) x = rng.uniform(-16, 16);
    seeds[i] = evodyn::stream_seed(1, 0, i);
  }
  for (auto _ : state) benchmark::DoNotOptimize(evaluator->evaluate(params, seeds).errors.data());
  state.counters["evaluations_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations() * params.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EvaluatorBatch)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

// What starting a run costs per compiled body, and what sharing one costs instead: before the
// task-model split every evaluation worker (and every re-scoring worker) compiled its own.
void BM_CompileBody(benchmark::State& state, const char* file, bool simulation_only) {
  for (auto _ : state)
    benchmark::DoNotOptimize(simulation_only ? evodyn::load_simulation_model(file) : evodyn::load_model(file));
}
BENCHMARK_CAPTURE(BM_CompileBody, chemotaxis, "chemotaxis.xml", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CompileBody, insect, "insect.xml", false)->Unit(benchmark::kMillisecond);

void BM_StartEpisode(benchmark::State& state, const char* task) {
  const auto model = evodyn::load_task_model(evodyn::experiment_defaults(task, evodyn::shipped_task_kinds()),
                                             evodyn::shipped_task_kinds());
  for (auto _ : state) benchmark::DoNotOptimize(model->start_episode());
}
BENCHMARK_CAPTURE(BM_StartEpisode, chemotaxis, "chemotaxis")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_StartEpisode, walker, "walker")->Unit(benchmark::kMicrosecond);
