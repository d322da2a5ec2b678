// The per-frame colour stages (§5.3.1, §5.3.3, §5.3.5) against the former three full-frame
// passes, in one run: the full 640x480 frame and a 200x200 region around the glove.
//
//   Old/*          W-baked 32^3 table lookup, then denoiseIds, then a counting pass (the
//                  tracker's former stage 1; every new W also cost Old/TableRebuild)
//   New/*          ColourClassifier::classifyRegion: Q12 W per pixel + model-only table,
//                  fused 3x3 denoise and count, one pass
//   PoseAssisted/* the whole §5.3.3 refinement of a 200x200 region (grid side as the arg)
//   Distances/*    only the per-pixel ten Mahalanobis distances: table read vs direct float
//                  evaluation of the ten quadratic forms (why the refinement uses the table)
//   WhiteBalance/* §5.3.5 update; §5.3.1 recovery search over 8 cached W (count-only passes)
//
// usage: colour_bench [Google Benchmark flags]
#include "chromocap/colour_classifier.h"
#include "chromocap/garment.h"
#include "chromocap/pose_assisted_classifier.h"
#include "chromocap/white_balance_tracker.h"

#include <benchmark/benchmark.h>

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <utility>
#include <vector>

namespace chromocap::bench {
namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr std::array<std::array<int, 3>, kColourCount> kPalette = {{
    {200, 30, 30},  {30, 170, 50},  {30, 50, 200},  {220, 210, 40}, {200, 40, 190},
    {40, 190, 200}, {235, 130, 25}, {110, 40, 150}, {235, 150, 195}, {150, 225, 120},
}};

ColourModel paletteModel() {
  ColourModel m;
  for (int k = 0; k < kColourCount; ++k) {
    const auto& c = kPalette[static_cast<std::size_t>(k)];
    m.colours[static_cast<std::size_t>(k)] = {Vec3f(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])),
                                              Mat3f::Identity() * (25.0f + kColourQuantisationVariance)};
  }
  return m;
}

void fill(Image<std::uint8_t>& img, int x0, int y0, int x1, int y1, std::uint8_t id) {
  for (int y = std::max(y0, 0); y < std::min(y1, img.height()); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, img.width()); ++x) img.at(x, y) = id;
}

// A glove of 20 patches about 200 pixels across at the frame's centre, under a warm cast with
// sensor noise, on a textured background.
struct Scene {
  ColourModel model = paletteModel();
  Image<std::uint8_t> patches{kWidth, kHeight};
  RgbImage frame{kWidth, kHeight};
  Mat3f cast;
  ImageRegion region{220, 140, 420, 340};
  Scene() {
    cast << 1.0f, 0.05f, 0.0f, 0.02f, 0.85f, 0.02f, 0.0f, 0.05f, 0.7f;
    const int cx = 330, cy = 270, s = 90;
    for (int q = 0; q < 6; ++q) {
      fill(patches, cx - s / 2 + (q % 2) * s / 2, cy - s / 2 + (q / 2) * s / 3, cx - s / 2 + (q % 2 + 1) * s / 2 - 1,
           cy - s / 2 + (q / 2 + 1) * s / 3 - 1, static_cast<std::uint8_t>(1 + q));
    }
    for (int f = 0; f < 4; ++f) {
      for (int j = 0; j < 3; ++j) {
        const int x0 = cx - s / 2 + f * s / 4 + 3, y1 = cy - s / 2 - 1 - j * s / 4;
        fill(patches, x0, y1 - s / 4 + 1, x0 + s / 6, y1, static_cast<std::uint8_t>(7 + 3 * f + j));
      }
    }
    fill(patches, cx - s / 2 - s / 2, cy - s / 6, cx - s / 2 - s / 4, cy + s / 6, 19);
    fill(patches, cx - s / 2 - s / 4, cy - s / 6, cx - s / 2 - 1, cy + s / 6, 20);
    std::mt19937 rng(1);
    std::normal_distribution<float> noise(0.0f, 3.0f);
    std::uniform_int_distribution<int> texture(40, 200);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const std::uint8_t p = patches.at(x, y);
        std::uint8_t* px = frame.pixel(x, y);
        if (p == 0) {
          const int v = texture(rng);
          px[0] = static_cast<std::uint8_t>(v);
          px[1] = static_cast<std::uint8_t>(v * 9 / 10);
          px[2] = static_cast<std::uint8_t>(v * 8 / 10);
          continue;
        }
        const Vec3f c = cast * model.colours[defaultGlove().patchColour[p - 1u] - 1u].mean;
        for (int ch = 0; ch < 3; ++ch) px[ch] = static_cast<std::uint8_t>(std::clamp(std::lround(c[ch] + noise(rng)), 0l, 255l));
      }
    }
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

ImageRegion regionFor(bool full) { return full ? ImageRegion::whole(kWidth, kHeight) : scene().region; }

// The former stage 1: a W-baked table (the same entries as the model-only table under W = I),
// denoiseIds, then the tracker's counting pass.
void oldStage(benchmark::State& state) {
  Scene& s = scene();
  ColourClassifier classifier(s.model, kWidth);
  std::vector<std::uint8_t> lut(std::size_t{1} << (3 * kColourLutBits));
  for (std::size_t i = 0; i < lut.size(); ++i) {
    const std::uint8_t rgb[3] = {static_cast<std::uint8_t>((i >> (2 * kColourLutBits)) << (8 - kColourLutBits)),
                                 static_cast<std::uint8_t>(((i >> kColourLutBits) & 31u) << (8 - kColourLutBits)),
                                 static_cast<std::uint8_t>((i & 31u) << (8 - kColourLutBits))};
    lut[i] = classifier.lookup(rgb);
  }
  const ImageRegion region = regionFor(state.range(0) != 0);
  const RgbImageView view = subView(s.frame.view(), region);
  Image<std::uint8_t> raw(region.width(), region.height()), ids(region.width(), region.height());
  for (auto _ : state) {
    for (int y = 0; y < view.height; ++y) {
      const std::uint8_t* in = view.row(y);
      std::uint8_t* out = raw.view().row(y);
      for (int x = 0; x < view.width; ++x, in += 3) out[x] = lut[colourLutIndex(in)];
    }
    denoiseIds(std::as_const(raw).view(), ids.view());
    int glove = 0;
    for (int y = 0; y < ids.height(); ++y)
      for (int x = 0; x < ids.width(); ++x) glove += ids.at(x, y) != kBackground;
    benchmark::DoNotOptimize(glove);
  }
}

void newStage(benchmark::State& state) {
  Scene& s = scene();
  ColourClassifier classifier(s.model, kWidth);
  const WhiteBalanceQ12 w = WhiteBalanceQ12::fromMatrix(s.cast.inverse());
  const ImageRegion region = regionFor(state.range(0) != 0);
  Image<std::uint8_t> ids(region.width(), region.height());
  int glove = 0;
  for (auto _ : state) {
    glove = classifier.classifyRegion(s.frame.view(), region, w, {}, ids.view()).glovePixels;
    benchmark::DoNotOptimize(glove);
  }
  state.counters["glove"] = glove;
}

void tableRebuild(benchmark::State& state) {
  ColourClassifier classifier(scene().model);
  float t = 3.0f;
  for (auto _ : state) {
    classifier.setThreshold(t);
    t = t == 3.0f ? 3.0001f : 3.0f;
  }
}

void poseAssisted(benchmark::State& state) {
  Scene& s = scene();
  PoseAssistedConfig config;
  config.maxGridSide = static_cast<int>(state.range(0));
  Result<PoseAssistedClassifier> pac = PoseAssistedClassifier::create(s.model, defaultGlove(), config);
  Image<std::uint8_t> colours(s.region.width(), s.region.height()), labels(s.region.width(), s.region.height());
  const PoseAssistedInput input{s.frame.view(), s.region, WhiteBalanceQ12::fromMatrix(s.cast.inverse()),
                                std::as_const(s.patches).view(), 200.0f, {}};
  PoseAssistedStats stats;
  for (auto _ : state) {
    stats = pac->classify(input, {colours.view(), labels.view()});
    benchmark::DoNotOptimize(stats);
  }
  state.counters["classified"] = stats.classified;
  state.counters["cell"] = stats.cellSize;
}

// Only the ten distances per pixel of the region, summed so that nothing is optimised away.
void distancesTable(benchmark::State& state) {
  Scene& s = scene();
  Result<PoseAssistedClassifier> pac = PoseAssistedClassifier::create(s.model, defaultGlove());
  const WhiteBalanceQ12 w = WhiteBalanceQ12::fromMatrix(s.cast.inverse());
  for (auto _ : state) {
    std::uint32_t sum = 0;
    for (int y = s.region.y0; y < s.region.y1; ++y) {
      const std::uint8_t* px = s.frame.view().pixel(s.region.x0, y);
      for (int x = 0; x < s.region.width(); ++x, px += 3) {
        std::uint8_t b[3];
        w.apply(px, b);
        const std::uint8_t* m = pac->distances(b);
        for (int k = 0; k < kColourCount; ++k) sum += m[k];
      }
    }
    benchmark::DoNotOptimize(sum);
  }
}

void distancesDirect(benchmark::State& state) {
  Scene& s = scene();
  std::array<Mat3f, kColourCount> precision;
  for (std::size_t k = 0; k < precision.size(); ++k) precision[k] = s.model.colours[k].covariance.inverse();
  const Mat3f w = s.cast.inverse();
  for (auto _ : state) {
    float sum = 0.0f;
    for (int y = s.region.y0; y < s.region.y1; ++y) {
      const std::uint8_t* px = s.frame.view().pixel(s.region.x0, y);
      for (int x = 0; x < s.region.width(); ++x, px += 3) {
        const Vec3f v = w * Vec3f(px[0], px[1], px[2]);
        for (std::size_t k = 0; k < precision.size(); ++k) {
          const Vec3f d = v - s.model.colours[k].mean;
          sum += std::sqrt(d.dot(precision[k] * d));
        }
      }
    }
    benchmark::DoNotOptimize(sum);
  }
}

void whiteBalanceUpdate(benchmark::State& state) {
  Scene& s = scene();
  Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(s.model, defaultGlove(), Mat3f::Identity());
  ColourClassifier classifier(s.model, kWidth);
  Image<std::uint8_t> ids(s.region.width(), s.region.height());
  classifier.classifyRegion(s.frame.view(), s.region, WhiteBalanceQ12::fromMatrix(s.cast.inverse()), {}, ids.view());
  for (auto _ : state) {
    const WhiteBalanceUpdate u = tracker->update(s.frame.view(), s.region, std::as_const(s.patches).view(), std::as_const(ids).view());
    benchmark::DoNotOptimize(u);
  }
}

void recoverySearch(benchmark::State& state) {
  Scene& s = scene();
  Result<WhiteBalanceTracker> tracker = WhiteBalanceTracker::create(s.model, defaultGlove(), Mat3f::Identity());
  ColourClassifier classifier(s.model, kWidth);
  // Fill the cache with 8 distinct illuminants (W = I first).
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> gain(0.5f, 1.5f);
  Image<std::uint8_t> patches = s.patches;
  while (tracker->references().size() < 8) {
    RgbImage lit(kWidth, kHeight);
    const Vec3f g(gain(rng), gain(rng), gain(rng));
    for (int y = s.region.y0; y < s.region.y1; ++y)
      for (int x = s.region.x0; x < s.region.x1; ++x)
        for (int ch = 0; ch < 3; ++ch)
          lit.pixel(x, y)[ch] = static_cast<std::uint8_t>(std::min(255.0f, g[ch] * s.frame.view().pixel(x, y)[ch]));
    tracker->update(lit.view(), s.region, std::as_const(patches).view(), {});
  }
  Image<std::uint8_t> ids(s.region.width(), s.region.height());
  // A fresh tracker each time would allocate: keep one whose current W fails, so every
  // iteration searches all references.
  const int expected = 1 << 30;
  for (auto _ : state) {
    const WhiteBalanceClassification c = tracker->classify(classifier, s.frame.view(), s.region, {}, expected, ids.view());
    benchmark::DoNotOptimize(c);
  }
}

}  // namespace
}  // namespace chromocap::bench

int main(int argc, char** argv) {
  using namespace chromocap::bench;
  benchmark::Initialize(&argc, argv);
  benchmark::RegisterBenchmark("Old/FullFrame", oldStage)->Arg(1)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("New/FullFrame", newStage)->Arg(1)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("Old/Region200", oldStage)->Arg(0)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("New/Region200", newStage)->Arg(0)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("Old/TableRebuild", tableRebuild)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("PoseAssisted/Region200", poseAssisted)->Arg(32)->Arg(64)->Arg(100)->ArgName("grid")->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("Distances/Region200/Table", distancesTable)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("Distances/Region200/DirectFloat", distancesDirect)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("WhiteBalance/Update200", whiteBalanceUpdate)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("WhiteBalance/RecoverySearch8x200", recoverySearch)->Unit(benchmark::kMicrosecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
