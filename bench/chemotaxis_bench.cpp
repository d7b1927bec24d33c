// Cost of the chemotaxis simulation: a raw mj_step of the world as simulated (without its
// display-only geoms) and of the whole file, a raw mj_step plus a
// 6-neuron CTRNN step, the full control step (sensing + CTRNN + ctrl + mj_step + arena
// clamp), and whole evaluations (the default 8 trials of 1000 steps). The full step should cost at
// most 1.3x the raw mj_step + CTRNN step.
#include <benchmark/benchmark.h>

#include "evodyn/experiment/experiment.hpp"
#include "evodyn/tasks/task_list.hpp"
#include "evodyn/tasks/chemotaxis/task.hpp"

namespace evodyn {
namespace {

std::vector<double> random_parameters(const Config& config, const TaskModel& model) {
  const Encoding encoding = make_encoding(config, model.parameters());
  Rng rng(3);
  Bits bits(encoding.bit_count());
  for (auto& b : bits) b = rng.bit();
  return encoding.decode(bits);
}

void raw_steps(benchmark::State& state, const ModelPtr& model) {
  const DataPtr data = make_data(model.get());
  data->ctrl[0] = 0.6;
  data->ctrl[1] = 0.5;
  for (auto _ : state) {
    mj_step(model.get(), data.get());
    benchmark::DoNotOptimize(data->qpos[0]);
    // Stay in a small region without touching the hot path's cost.
    if (data->qpos[0] > 100) data->qpos[0] = -100;
  }
}

void BM_RawMjStep(benchmark::State& state) { raw_steps(state, load_simulation_model("chemotaxis.xml")); }
BENCHMARK(BM_RawMjStep);

void BM_RawMjStepWithDisplayGeoms(benchmark::State& state) { raw_steps(state, load_model("chemotaxis.xml")); }
BENCHMARK(BM_RawMjStepWithDisplayGeoms);

void BM_RawMjStepPlusCtrnn(benchmark::State& state) {
  const Config config = evodyn::experiment_defaults("chemotaxis", evodyn::shipped_task_kinds());
  Ctrnn net;
  build_chemotaxis_network(ChemotaxisArchitecture::Bilateral6, random_parameters(config, ChemotaxisModel(config)),
                           net);
  const ModelPtr model = load_simulation_model("chemotaxis.xml");
  const DataPtr data = make_data(model.get());
  for (auto _ : state) {
    net.step(0.1);
    data->ctrl[0] = net.output(2);
    data->ctrl[1] = net.output(3);
    mj_step(model.get(), data.get());
    benchmark::DoNotOptimize(data->qpos[0]);
    if (data->qpos[0] > 100) data->qpos[0] = -100;
  }
}
BENCHMARK(BM_RawMjStepPlusCtrnn);

void BM_EnvStep(benchmark::State& state) {
  const Config config = evodyn::experiment_defaults("chemotaxis", evodyn::shipped_task_kinds());
  const ChemotaxisModel model(config);
  ChemotaxisAgent agent(model);
  agent.set_parameters(random_parameters(config, model));
  agent.reset({-150, -150, 0.3}, std::vector<double>(6, 0.0));
  for (auto _ : state) {
    agent.step();
    benchmark::DoNotOptimize(agent.x());
  }
}
BENCHMARK(BM_EnvStep);

void BM_Evaluation(benchmark::State& state) {
  const Config config = evodyn::experiment_defaults("chemotaxis", evodyn::shipped_task_kinds());
  const ChemotaxisModel model(config);
  ChemotaxisEpisode episode(model);
  const auto params = random_parameters(config, model);
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(episode.evaluate(params, rng));
  state.SetItemsProcessed(state.iterations());  // items/s = evaluations per second, one thread
}
BENCHMARK(BM_Evaluation)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace evodyn
