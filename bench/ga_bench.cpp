// One generation's bookkeeping of the GA at the hexapod's size (population 500,
// 50 parameters x 4 bits): record (statistics, saved structures, convergence),
// then advance (sigma scaling, SUS, shuffle, crossover, mutation, elitism, DPE).
// Evaluation is left out: errors come from a table.
#include <benchmark/benchmark.h>

#include <numeric>

#include "evodyn/ga/genetic_algorithm.hpp"

namespace evodyn {
namespace {

void BM_GenerationBookkeeping(benchmark::State& state) {
  std::vector<ParamSpec> params;
  for (int i = 0; i < 50; ++i) params.push_back({"w" + std::to_string(i), ParamKind::Weight});
  GaSettings settings;  // the Appendix: 500, crossover 0.6, options cela, DPE
  settings.population_size = 500;
  settings.mutation_rate = 0.0001;
  settings.dpe_time_constant = 50.0;
  settings.total_trials = std::int64_t{1} << 62;
  GeneticAlgorithm ga(settings, Encoding(params, 4, KindRanges{}, Grid::GAucsd), 1);

  std::vector<std::size_t> indices(500);
  std::iota(indices.begin(), indices.end(), std::size_t{0});
  Rng rng(2);
  std::vector<double> errors(500 * 64);
  for (double& e : errors) e = 1000.0 * rng.uniform();
  std::size_t table = 0;
  for (auto _ : state) {
    ga.record(indices, std::span(errors).subspan(500 * (table++ % 64), 500), 0);
    benchmark::DoNotOptimize(ga.advance());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GenerationBookkeeping)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace evodyn
