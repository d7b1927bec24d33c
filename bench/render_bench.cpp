// Frames per second of off-screen rendering (scene update + render + readPixels)
// at 640x480, with the fast defaults (no shadows, reflections or skybox) and with
// them all on, on the shipped models and on a scene that has all three to draw.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/render/offscreen_renderer.hpp"

namespace evodyn {
namespace {

const char* kRichScene = R"(
<mujoco>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.4 0.6 0.8" rgb2="0 0 0" width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.3 0.4 0.5" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.2"/>
  </asset>
  <worldbody>
    <light pos="0 0 10" dir="0 0 -1" castshadow="true"/>
    <geom type="plane" size="10 10 0.1" material="grid"/>
    <body name="torso" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="1 0.4 0.1" rgba="0.8 0.3 0.2 1"/>
      <geom type="capsule" fromto="0.8 0.4 0 0.8 1.4 -0.9" size="0.08"/>
      <geom type="capsule" fromto="-0.8 0.4 0 -0.8 1.4 -0.9" size="0.08"/>
      <geom type="capsule" fromto="0.8 -0.4 0 0.8 -1.4 -0.9" size="0.08"/>
      <geom type="capsule" fromto="-0.8 -0.4 0 -0.8 -1.4 -0.9" size="0.08"/>
    </body>
  </worldbody>
</mujoco>)";

ModelPtr bench_model(int which) {
  if (which == 0) return load_model_from_string(kRichScene, "bench scene");
  return load_model((std::filesystem::path(EVODYN_SOURCE_DIR) / "mjcf" / (which == 1 ? "insect.xml" : "chemotaxis.xml")).string());
}

// Args: model (0 rich scene, 1 insect, 2 chemotaxis), effects (0 off: the default, 1 shadows +
// reflections + skybox), multisamples. The CPU column is the whole process's, llvmpipe's threads included.
void BM_RenderFrame(benchmark::State& state) {
  const ModelPtr model = bench_model(static_cast<int>(state.range(0)));
  const DataPtr data = make_data(model.get());
  mj_forward(model.get(), data.get());
  RenderSettings settings;
  settings.shadows = settings.reflections = settings.skybox = state.range(1) != 0;
  settings.multisamples = static_cast<int>(state.range(2));
  OffscreenRenderer renderer(model.get(), settings);
  SceneCamera camera(model.get(), CameraSettings{});
  RgbImage frame;
  for (auto _ : state) {
    renderer.render(model.get(), data.get(), camera, "t = 1.0", frame);
    benchmark::DoNotOptimize(frame.pixels.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)
    ->ArgNames({"model", "effects", "samples"})
    ->Args({0, 0, 4})->Args({0, 1, 4})->Args({0, 0, 0})
    ->Args({1, 0, 4})->Args({1, 1, 4})->Args({1, 0, 0})
    ->Args({2, 0, 4})->Args({2, 1, 4})->Args({2, 0, 0})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
}  // namespace evodyn
