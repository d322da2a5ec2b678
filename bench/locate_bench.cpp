// Google Benchmark: the §5.1 histogram locator on a simulated 640x480 frame (colourful clutter,
// the glove-coloured distractors, an occluder): the full-frame search, a region search around
// a 200 px crop of the hand (the tracker's case while it keeps the glove), and the background
// model's update and foreground mask.
#include "chromocap/background_model.h"
#include "chromocap/histogram_locator.h"
#include "sim/frame_simulator.h"

#include <benchmark/benchmark.h>

namespace {

using namespace chromocap;

const sim::SimulatedFrame& frame() {
  static const sim::SimulatedFrame f = [] {
    sim::SimulationConfig config;
    config.background = sim::BackgroundKind::Colourful;
    config.distractors = true;
    config.occluders = 1;
    sim::FrameSimulator simulator(HandModel::create(), defaultGlove(), config);
    return simulator.renderPose(HandModel::neutralPose(), 0);
  }();
  return f;
}

// A 200 px crop centred on the hand's joints.
ImageRegion handCrop() {
  Vec2f centre = Vec2f::Zero();
  for (const Vec2f& j : frame().truth.joints2) centre += j;
  centre /= static_cast<float>(frame().truth.joints2.size());
  const int cx = static_cast<int>(centre.x()), cy = static_cast<int>(centre.y());
  return {cx - 100, cy - 100, cx + 100, cy + 100};
}

void locateFullFrame(benchmark::State& state) {
  const RgbImageView view = frame().image.view();
  auto locator = HistogramLocator::create(HistogramLocatorConfig{}, view.width, view.height);
  if (!locator) return state.SkipWithError(locator.message().c_str());
  LocatorResult result;
  for (auto _ : state) {
    locator->locate(view, ImageRegion::whole(view.width, view.height), result);
    benchmark::DoNotOptimize(result);
  }
  state.counters["windows"] = result.windows;
  state.counters["u_max"] = result.uMax;
}
BENCHMARK(locateFullFrame)->Unit(benchmark::kMicrosecond);

// range(0): the search region's side in percent of the 200 px crop (150: the default factor).
void locateAroundCrop(benchmark::State& state) {
  const RgbImageView view = frame().image.view();
  auto locator = HistogramLocator::create(HistogramLocatorConfig{}, view.width, view.height);
  if (!locator) return state.SkipWithError(locator.message().c_str());
  const ImageRegion region =
      searchRegionAround(handCrop(), static_cast<float>(state.range(0)) / 100.0f, view.width, view.height);
  LocatorResult result;
  for (auto _ : state) {
    locator->locate(view, region, result);
    benchmark::DoNotOptimize(result);
  }
  state.counters["windows"] = result.windows;
  state.counters["region_px"] = region.width();
}
BENCHMARK(locateAroundCrop)->Arg(150)->Arg(200)->Unit(benchmark::kMicrosecond);

void backgroundUpdate(benchmark::State& state) {
  const RgbImageView view = frame().image.view();
  auto model = BackgroundModel::create(BackgroundModelConfig{}, view.width, view.height);
  if (!model) return state.SkipWithError(model.message().c_str());
  model->update(view);
  for (auto _ : state) {
    model->update(view, handCrop());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(backgroundUpdate)->Unit(benchmark::kMicrosecond);

void backgroundMask(benchmark::State& state) {
  const RgbImageView view = frame().image.view();
  auto model = BackgroundModel::create(BackgroundModelConfig{}, view.width, view.height);
  if (!model) return state.SkipWithError(model.message().c_str());
  model->update(view);
  Image<std::uint8_t> mask(view.width, view.height);
  for (auto _ : state) {
    model->foreground(view, ImageRegion::whole(view.width, view.height), mask.view());
    benchmark::DoNotOptimize(mask.data());
  }
}
BENCHMARK(backgroundMask)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
