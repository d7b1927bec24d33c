// Cost of the 3-D insect (mjcf/insect3d.xml, gravity 5): a raw mj_step of the model, one
// control step (0.1 time units: the switch rule, contacts and records around a whole number of
// mj_steps) under a scripted tripod, and one under the 30-neuron network of a random genome.
// The argument is the MuJoCo timestep in thousandths; each benchmark also reports how a scripted
// tripod walks one trial (220 time units) at that timestep, to compare against half of it.
// EVODYN_WALKER3D_MODEL=FILE measures another MJCF (a variant of the body) the same way.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <numbers>

#include "evodyn/experiment/experiment.hpp"
#include "evodyn/tasks/task_list.hpp"
#include "evodyn/tasks/walker3d/task.hpp"
#include "tests/support/random_params.hpp"
#include "tests/support/scripted_tripod.hpp"

namespace evodyn {
namespace {

constexpr double kTripodPeriod = 6.0;

std::shared_ptr<const Walker3dModel> model_at(const benchmark::State& state) {
  Config config = experiment_defaults("walker3d", shipped_task_kinds());
  config.set("task.mujoco_timestep", static_cast<double>(state.range(0)) / 1000.0);
  if (const char* variant = std::getenv("EVODYN_WALKER3D_MODEL")) config.set("task.model", std::string(variant));
  return load_walker3d_model(config);
}

Insect3dBody standing_body(const Walker3dModel& model) {
  Insect3dBody body(model.body_model(), model.layout(), model.settings().control_step,
                    model.settings().min_double_stance);
  body.reset(std::vector<double>(body.leg_count(), 0.0), model.settings().settle);
  return body;
}

// The scripted tripod's walk of one trial length (220 time units) at this timestep.
void report_tripod_walk(benchmark::State& state, const Walker3dModel& model) {
  Insect3dBody body = standing_body(model);
  for (int k = 0; k < 2200; ++k) testing::step_scripted_tripod(body, kTripodPeriod);
  const Walk3dRecord& walk = body.record();
  state.counters["tripod_distance"] = walk.distance;
  state.counters["tripod_falls"] = walk.falls;
  state.counters["tripod_slip"] = walk.slip;
  state.counters["tripod_roll_deg"] = walk.max_roll * 180 / std::numbers::pi;
  state.counters["tripod_pitch_deg"] = walk.max_pitch * 180 / std::numbers::pi;
  state.counters["tripod_drift_deg"] = walk.heading_drift * 180 / std::numbers::pi;
}

void BM_Walker3dRawMjStep(benchmark::State& state) {
  const auto model = model_at(state);
  Insect3dBody body = standing_body(*model);
  // A walking state: the tripod's first half period, then the bare physics from there.
  for (int k = 0; k < 20; ++k) testing::step_scripted_tripod(body, kTripodPeriod);
  DataPtr d = make_data(model->body_model());
  mj_copyData(d.get(), model->body_model(), body.data());
  for (auto _ : state) mj_step(model->body_model(), d.get());
  benchmark::DoNotOptimize(d->qpos[0]);
  report_tripod_walk(state, *model);
}
BENCHMARK(BM_Walker3dRawMjStep)->Arg(10)->Arg(20)->Arg(25)->Arg(50);

void BM_Walker3dScriptedControlStep(benchmark::State& state) {
  const auto model = model_at(state);
  Insect3dBody body = standing_body(*model);
  for (auto _ : state) testing::step_scripted_tripod(body, kTripodPeriod);
  benchmark::DoNotOptimize(body.data()->qpos[0]);
  report_tripod_walk(state, *model);
}
BENCHMARK(BM_Walker3dScriptedControlStep)->Arg(10)->Arg(20)->Arg(25)->Arg(50);

// Walks of a random genome, 22 time units each after the settling: items are control steps,
// so the time per item is the cost of one step of network and body.
void BM_Walker3dNetworkControlStep(benchmark::State& state) {
  const auto model = model_at(state);
  Walker3dEpisode episode(*model);
  episode.configure(testing::random_params(model->parameters(), 3));
  Rng rng(1);
  const WalkStart start = model->draw_start(rng);
  constexpr double kWalk = 22.0;
  const double steps = (kWalk + model->settings().settle) / model->settings().control_step;
  for (auto _ : state) benchmark::DoNotOptimize(episode.run(start, true, kWalk).distance);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * std::lround(steps)));
  report_tripod_walk(state, *model);
}
BENCHMARK(BM_Walker3dNetworkControlStep)->Arg(10)->Arg(20)->Arg(25)->Arg(50);

}  // namespace
}  // namespace evodyn
