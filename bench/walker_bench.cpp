// Cost of the insect: a raw mj_step (as the task runs the model, and with MuJoCo's constraint
// stage disabled, the floor any formulation of the feet pays), mj_step plus the 30-neuron network,
// the full control step (network, feet, stance thrust, stability, mj_step), and whole evaluations.
#include <benchmark/benchmark.h>

#include "evodyn/experiment/experiment.hpp"
#include "evodyn/tasks/task_list.hpp"
#include "evodyn/config/config.hpp"
#include "evodyn/ctrnn/ctrnn.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/tasks/walker/task.hpp"
#include "tests/support/random_params.hpp"

namespace evodyn {
namespace {

// Every motor commanded, half of them against their hip limits, as in a walk.
DataPtr driven_insect(const mjModel* m) {
  DataPtr d = make_data(m);
  for (int i = 0; i < m->nu; ++i) d->ctrl[i] = (i % 2 ? -0.5 : 0.5);
  return d;
}

Ctrnn random_network(int neurons) {
  Rng rng(7);
  Ctrnn net(neurons);
  for (int i = 0; i < neurons; ++i) {
    net.set_time_constant(i, rng.uniform(0.5, 5.0));
    net.set_threshold(i, rng.uniform(-4.0, 4.0));
    for (int j = 0; j < neurons; ++j) net.set_weight(i, j, rng.uniform(-16.0, 16.0));
  }
  return net;
}

void BM_RawMjStep(benchmark::State& state) {
  ModelPtr m = load_model("insect.xml");
  DataPtr d = driven_insect(m.get());
  for (auto _ : state) mj_step(m.get(), d.get());
  benchmark::DoNotOptimize(d->qpos[0]);
}
BENCHMARK(BM_RawMjStep);

void BM_RawMjStepWithoutConstraints(benchmark::State& state) {
  ModelPtr m = load_model("insect.xml");
  m->opt.disableflags |= mjDSBL_CONSTRAINT;
  DataPtr d = driven_insect(m.get());
  for (auto _ : state) mj_step(m.get(), d.get());
  benchmark::DoNotOptimize(d->qpos[0]);
}
BENCHMARK(BM_RawMjStepWithoutConstraints);

void BM_RawMjStepPlusCtrnn(benchmark::State& state) {
  ModelPtr m = load_model("insect.xml");
  DataPtr d = driven_insect(m.get());
  Ctrnn net = random_network(30);
  for (auto _ : state) {
    net.step(0.1);
    mj_step(m.get(), d.get());
  }
  benchmark::DoNotOptimize(net.output(0));
}
BENCHMARK(BM_RawMjStepPlusCtrnn);

// Full control steps, walked in trials of 220 time units with fresh random genomes.
void BM_EnvStep(benchmark::State& state) {
  const Config config = evodyn::experiment_defaults("walker", evodyn::shipped_task_kinds());
  const WalkerModel model(config, true);
  WalkerEpisode episode(model);
  Rng rng(3);
  std::uint64_t seed = 1;
  long steps = 0;
  for (auto _ : state) {
    episode.configure(testing::random_params(model.parameters(), seed++));
    episode.run(model.draw_start(rng), true, 220.0);
    steps += std::lround(220.0 / episode.body().dt());
  }
  state.SetItemsProcessed(steps);
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_EnvStep)->Unit(benchmark::kMillisecond);

// Whole evaluations with a config's defaults: the GA's unit of work.
void BM_Evaluation(benchmark::State& state, const char* task_name) {
  const Config config = evodyn::experiment_defaults(task_name, evodyn::shipped_task_kinds());
  const auto model = load_task_model(config, shipped_task_kinds());
  const auto episode = model->start_episode();
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Rng rng(seed);
    benchmark::DoNotOptimize(episode->evaluate(testing::random_params(model->parameters(), seed++), rng));
  }
  state.counters["evaluations_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Evaluation, walker, "walker")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Evaluation, leg, "leg")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace evodyn
