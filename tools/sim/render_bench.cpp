// Google Benchmark: the core rasterizer on the glove mesh at 640x480 and 160x120 (§5.3.3: the
// tracker rasterizes its estimate every frame), and a whole simulated frame.
#include "chromocap/hand_model.h"
#include "chromocap/rasterizer.h"
#include "sim/frame_simulator.h"

#include <benchmark/benchmark.h>

namespace {

using namespace chromocap;

void rasterizeHand(benchmark::State& state) {
  const HandModel model = HandModel::create();
  PosedMesh posed;
  model.pose(HandModel::neutralPose(), posed);
  const CameraIntrinsics camera = CameraIntrinsics{}.scaled(static_cast<int>(state.range(0)),
                                                             static_cast<int>(state.range(1)));
  Rasterizer rasterizer(camera.width, camera.height, static_cast<int>(model.mesh().vertices.size()));
  Image<std::uint8_t> ids(camera.width, camera.height);
  Image<std::int32_t> triangles(camera.width, camera.height);
  for (auto _ : state) {
    rasterizer.render(model.mesh(), posed, camera, {ids.view(), triangles.view(), {}});
    benchmark::DoNotOptimize(ids.data());
  }
  state.counters["triangles"] = static_cast<double>(model.mesh().triangles.size());
  state.counters["pixels"] = rasterizer.stats().pixelsCovered;
}
BENCHMARK(rasterizeHand)->Args({640, 480})->Args({160, 120})->Unit(benchmark::kMicrosecond);

void simulateFrame(benchmark::State& state) {
  const HandModel model = HandModel::create();
  sim::SimulationConfig config;
  config.motionBlurSamples = static_cast<int>(state.range(0));
  config.distractors = true;
  sim::FrameSimulator simulator(model, defaultGlove(), config);
  int frame = 0;
  for (auto _ : state) {
    const sim::SimulatedFrame f = simulator.renderPose(HandModel::neutralPose(), frame++);
    benchmark::DoNotOptimize(f.image.data());
  }
}
BENCHMARK(simulateFrame)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
