// What body genes cost: one genome's body built without the cache (the template edited by the
// generator, compiled by MuJoCo, its legs read), each part alone, and an episode moving to another
// cached body, next to one whole evaluation of configs/walker_body_genes.toml on a cached body;
// the same for configs/chemotaxis_body_genes.toml (sites moved, display-only geoms stripped,
// compiled), with a lookup of a cached body.
#include <benchmark/benchmark.h>

#include "evodyn/base/read_file.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/tasks/chemotaxis/task.hpp"
#include "evodyn/tasks/task_list.hpp"
#include "evodyn/tasks/walker/task.hpp"
#include "tests/support/random_params.hpp"

namespace evodyn {
namespace {

Config body_genes_config() {
  return load_experiment(EVODYN_SOURCE_DIR "/configs/walker_body_genes.toml", shipped_task_kinds());
}

// Gene values no earlier iteration used: a fresh body every time.
std::vector<double> fresh_genes(std::uint64_t k) {
  const double f = static_cast<double>(k % 4096) / 4096.0;
  return {10.0 + 10.0 * f, 8.0 + 8.0 * f, 0.3 + 0.4 * f};
}

void BM_BodyUncached(benchmark::State& state) {
  const WalkerModel model(body_genes_config(), true);
  const GenomeBodies& bodies = *model.genome_bodies();
  std::uint64_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(bodies.checked_insect(fresh_genes(k++), "bench"));
}
BENCHMARK(BM_BodyUncached)->Unit(benchmark::kMillisecond);

void BM_BodyEditOnly(benchmark::State& state) {
  const WalkerModel model(body_genes_config(), true);
  std::uint64_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model.genome_bodies()->xml(fresh_genes(k++)));
}
BENCHMARK(BM_BodyEditOnly)->Unit(benchmark::kMillisecond);

void BM_BodyCompileOnly(benchmark::State& state) {
  const WalkerModel model(body_genes_config(), true);
  const std::string xml = model.genome_bodies()->xml(fresh_genes(1));
  for (auto _ : state) benchmark::DoNotOptimize(load_model_from_string(xml, "bench"));
}
BENCHMARK(BM_BodyCompileOnly)->Unit(benchmark::kMillisecond);

// A genome on another body than the episode's last: the episode copies the cached model and
// makes its data (what a population of many bodies pays on top of a cache hit).
void BM_EpisodeSwitchesBody(benchmark::State& state) {
  const WalkerModel model(body_genes_config(), true);
  WalkerEpisode episode(model);
  auto a = testing::random_params(model.parameters(), 1), b = a;
  std::copy_n(fresh_genes(7).begin(), 3, b.end() - 3);
  std::uint64_t k = 0;
  for (auto _ : state) episode.configure(k++ % 2 ? a : b);
}
BENCHMARK(BM_EpisodeSwitchesBody)->Unit(benchmark::kMillisecond);

// One evaluation (110 time units, one trial) of random genomes that share one cached body.
void BM_EvaluationOnCachedBody(benchmark::State& state) {
  const WalkerModel model(body_genes_config(), true);
  WalkerEpisode episode(model);
  std::uint64_t seed = 1;
  for (auto _ : state) {
    auto params = testing::random_params(model.parameters(), seed);
    std::copy_n(fresh_genes(3).begin(), 3, params.end() - 3);
    Rng rng(seed++);
    benchmark::DoNotOptimize(episode.evaluate(params, rng));
  }
}
BENCHMARK(BM_EvaluationOnCachedBody)->Unit(benchmark::kMillisecond);

Config chemotaxis_body_genes_config() {
  return load_experiment(EVODYN_SOURCE_DIR "/configs/chemotaxis_body_genes.toml", shipped_task_kinds());
}

// Sensor angle and motor offset no earlier iteration used (4,096 apart, the cache holds 1,024).
std::vector<double> fresh_chemotaxis_genes(std::uint64_t k) {
  const double f = static_cast<double>(k % 4096) / 4096.0;
  return {0.2 + 1.3 * f, 1.0 + 4.0 * f};
}

// Through the cache, as an evaluation asks, with genes it never holds: edit + strip + compile.
void BM_ChemotaxisBodyUncached(benchmark::State& state) {
  const ChemotaxisModel model(chemotaxis_body_genes_config());
  std::uint64_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model.genome_bodies()->body(fresh_chemotaxis_genes(k++)));
}
BENCHMARK(BM_ChemotaxisBodyUncached)->Unit(benchmark::kMillisecond);

void BM_ChemotaxisBodyEditOnly(benchmark::State& state) {
  const ChemotaxisModel model(chemotaxis_body_genes_config());
  std::uint64_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model.genome_bodies()->xml(fresh_chemotaxis_genes(k++)));
}
BENCHMARK(BM_ChemotaxisBodyEditOnly)->Unit(benchmark::kMillisecond);

void BM_ChemotaxisBodyCached(benchmark::State& state) {
  const ChemotaxisModel model(chemotaxis_body_genes_config());
  const auto genes = fresh_chemotaxis_genes(5);
  model.genome_bodies()->body(genes);
  for (auto _ : state) benchmark::DoNotOptimize(model.genome_bodies()->body(genes));
}
BENCHMARK(BM_ChemotaxisBodyCached)->Unit(benchmark::kMicrosecond);

// One evaluation (8 starts of about 100 time units) of random genomes that share one cached body.
void BM_ChemotaxisEvaluationOnCachedBody(benchmark::State& state) {
  const ChemotaxisModel model(chemotaxis_body_genes_config());
  ChemotaxisEpisode episode(model);
  std::uint64_t seed = 1;
  for (auto _ : state) {
    auto params = testing::random_params(model.parameters(), seed);
    std::copy_n(fresh_chemotaxis_genes(3).begin(), 2, params.end() - 2);
    Rng rng(seed++);
    benchmark::DoNotOptimize(episode.evaluate(params, rng));
  }
}
BENCHMARK(BM_ChemotaxisEvaluationOnCachedBody)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace evodyn
