// Cost of one Euler step of Eq. 1 at the network sizes the paper's architectures use.
#include <benchmark/benchmark.h>

#include "evodyn/ctrnn/ctrnn.hpp"

namespace {

evodyn::Ctrnn random_network(int n) {
  evodyn::Rng rng(1);
  evodyn::Ctrnn net(n);
  for (int i = 0; i < n; ++i) {
    net.set_time_constant(i, rng.uniform(0.5, 5));
    net.set_threshold(i, rng.uniform(-4, 4));
    net.set_input(i, rng.uniform(-1, 1));
    for (int j = 0; j < n; ++j) net.set_weight(j, i, rng.uniform(-16, 16));
  }
  net.randomize_states(rng, -1, 1);
  return net;
}

void BM_CtrnnStep(benchmark::State& state) {
  evodyn::Ctrnn net = random_network(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    net.step(0.1);
    benchmark::DoNotOptimize(net.states().data());
  }
}
BENCHMARK(BM_CtrnnStep)->Arg(5)->Arg(6)->Arg(10)->Arg(30);

}  // namespace
