// Cost of the gait analysis of one 220-time-unit walk and of generating an
// eight-legged body: both run once per analysed genome, so they only need to be
// small next to the walk itself (~2,200 steps of several microseconds).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "evodyn/base/read_file.hpp"
#include "evodyn/analysis/gait.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/body/insect_generator.hpp"

namespace evodyn {
namespace {

GaitTrace tripod_trace() {
  GaitTrace t;
  t.legs = {"L1", "L2", "L3", "R1", "R2", "R3"};
  const int shifts[] = {0, 50, 0, 50, 0, 50};
  for (int i = 0; i < 2201; ++i) {
    t.time.push_back(0.1 * i);
    t.body_x.push_back(0.2 * i);
    std::vector<std::uint8_t> down;
    for (const int shift : shifts) down.push_back((i + shift) % 100 >= 30 ? 1 : 0);
    t.foot_down.push_back(down);
    t.stable.push_back(1);
  }
  return t;
}

void BM_AnalyzeGait(benchmark::State& state) {
  const GaitTrace trace = tripod_trace();
  for (auto _ : state) benchmark::DoNotOptimize(analyze_gait(trace, {.transient = 55.0}));
}
BENCHMARK(BM_AnalyzeGait);

void BM_GenerateEightLeggedInsect(benchmark::State& state) {
  const std::string shipped = read_file(std::filesystem::path(EVODYN_SOURCE_DIR) / "mjcf" / "insect.xml");
  for (auto _ : state) benchmark::DoNotOptimize(generate_insect(shipped, "insect.xml", {.legs_per_side = 4}));
}
BENCHMARK(BM_GenerateEightLeggedInsect);

}  // namespace
}  // namespace evodyn
