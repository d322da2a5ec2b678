#include "hue_chart.h"

#include "sim/colour_space.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace chromocap::garment {
namespace {

// Normalised RGB keeps a little variance even for a perfectly flat patch: the 8-bit
// quantisation of each channel (variance 1/12 level^2), carried through r = R / (R + G + B).
constexpr double kQuantisationFloor = 1e-7;

std::uint8_t toByte(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

double chartHueDegrees(int index, int hueCount) {
  return 360.0 * static_cast<double>(index) / static_cast<double>(hueCount);
}

RgbSample chartHueSrgb(int index, int hueCount) {
  // HSV with S = V = 1: the hue sextant decides which channel is full, rising or falling.
  const double h = chartHueDegrees(index, hueCount) / 60.0;
  const int sextant = static_cast<int>(std::floor(h)) % 6;
  const double f = h - std::floor(h);
  double r = 0, g = 0, b = 0;
  switch (sextant) {
    case 0: r = 1, g = f, b = 0; break;
    case 1: r = 1 - f, g = 1, b = 0; break;
    case 2: r = 0, g = 1, b = f; break;
    case 3: r = 0, g = 1 - f, b = 1; break;
    case 4: r = f, g = 0, b = 1; break;
    default: r = 1, g = 0, b = 1 - f; break;
  }
  return {toByte(255 * r), toByte(255 * g), toByte(255 * b)};
}

Result<ChartModel> fitChartModel(std::span<const std::vector<RgbSample>> perHue,
                                 std::string source) {
  if (perHue.size() < 2) return Result<ChartModel>::error(source + ": a chart needs at least two hues");
  ChartModel model;
  model.source = std::move(source);
  for (std::size_t i = 0; i < perHue.size(); ++i) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
    int n = 0;
    for (const RgbSample& p : perHue[i]) {
      const double total = double(p[0]) + double(p[1]) + double(p[2]);
      if (total <= 0) continue;
      const Eigen::Vector2d rg(p[0] / total, p[1] / total);
      sum += rg;
      outer += rg * rg.transpose();
      ++n;
    }
    if (n < kMinColourSamples) {
      return Result<ChartModel>::error(model.source + ": hue " + std::to_string(i) + " (" +
                                       std::to_string(std::lround(chartHueDegrees(int(i), int(perHue.size())))) +
                                       " deg) has " + std::to_string(n) + " usable pixels, needs " +
                                       std::to_string(kMinColourSamples));
    }
    ChromaGaussian g;
    g.mean = sum / n;
    g.covariance = (outer - n * g.mean * g.mean.transpose()) / std::max(1, n - 1);
    g.covariance += kQuantisationFloor * Eigen::Matrix2d::Identity();
    g.covariance(1, 0) = g.covariance(0, 1);  // exactly symmetric, as the file stores it
    model.hues.push_back(g);
  }
  return model;
}

std::span<const ChartIlluminant> chartIlluminants() {
  // Linear-sRGB colours of the lights, normalised to green = 1 (approximate blackbody and LED
  // spectra integrated against sRGB primaries; good enough to tint the chart as a lamp does).
  static const std::array<ChartIlluminant, 3> kAll = {{
      {"daylight", Vec3f(1.00f, 1.00f, 1.00f), Vec3f(0.22f, 0.25f, 0.30f)},
      {"tungsten", Vec3f(1.55f, 1.00f, 0.45f), Vec3f(0.25f, 0.25f, 0.25f)},
      {"led", Vec3f(0.90f, 1.00f, 1.15f), Vec3f(0.33f, 0.25f, 0.14f)},
  }};
  return kAll;
}

Result<ChartIlluminant> findChartIlluminant(std::string_view name) {
  for (const ChartIlluminant& i : chartIlluminants())
    if (i.name == name) return i;
  return Result<ChartIlluminant>::error("unknown illuminant '" + std::string(name) +
                                        "' (daylight, tungsten, led)");
}

Status ChartSimulation::validate() const {
  if (views < 1 || views > 1000) return Status::error("ChartSimulation.views must be 1..1000 (got " + std::to_string(views) + ")");
  if (pixelsPerPatch < kMinColourSamples || pixelsPerPatch > 100000)
    return Status::error("ChartSimulation.pixelsPerPatch must be " + std::to_string(kMinColourSamples) + "..100000");
  if (!(noiseSigma >= 0 && noiseSigma < 50)) return Status::error("ChartSimulation.noiseSigma must be 0..50");
  if (!(shotNoise >= 0 && shotNoise < 5)) return Status::error("ChartSimulation.shotNoise must be 0..5");
  if (!(paperWhite > inkFloor && paperWhite <= 1 && inkFloor >= 0))
    return Status::error("ChartSimulation: need 0 <= inkFloor < paperWhite <= 1");
  if (hueCount < 2 || hueCount > 64) return Status::error("ChartSimulation.hueCount must be 2..64");
  return Status::ok();
}

Result<ChartModel> simulateChartModel(const ChartIlluminant& illuminant,
                                      const ChartSimulation& s) {
  if (Status v = s.validate(); !v) return v;
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<float> unit(0.0f, 1.0f);
  std::uniform_real_distribution<float> cosine(0.25f, 1.0f);
  // White balance on the paper under the key light at normal incidence, with auto-exposure
  // putting that paper at 90% of full scale (the camera's view of the sheet's margin).
  const Vec3f paper = s.paperWhite * (illuminant.ambient + illuminant.key);
  const Vec3f gain = (0.9f * Vec3f::Ones()).cwiseQuotient(paper);
  std::vector<std::vector<RgbSample>> perHue(static_cast<std::size_t>(s.hueCount));
  for (int view = 0; view < s.views; ++view) {
    const float incidence = cosine(rng);
    const Vec3f irradiance = illuminant.ambient + incidence * illuminant.key;
    for (int h = 0; h < s.hueCount; ++h) {
      const Vec3f nominal = sim::srgb8ToLinear(chartHueSrgb(h, s.hueCount));
      const Vec3f albedo = Vec3f::Constant(s.inkFloor) + (s.paperWhite - s.inkFloor) * nominal;
      const Vec3f linear = albedo.cwiseProduct(irradiance).cwiseProduct(gain);
      Vec3f encoded;
      for (int c = 0; c < 3; ++c) encoded[c] = 255.0f * sim::linearToSrgb(linear[c]);
      auto& pixels = perHue[static_cast<std::size_t>(h)];
      for (int k = 0; k < s.pixelsPerPatch; ++k) {
        RgbSample p{};
        for (int c = 0; c < 3; ++c) {
          const float sigma = std::sqrt(s.noiseSigma * s.noiseSigma + s.shotNoise * encoded[c]);
          p[static_cast<std::size_t>(c)] = toByte(encoded[c] + sigma * unit(rng));
        }
        pixels.push_back(p);
      }
    }
  }
  return fitChartModel(perHue, "simulated " + illuminant.name);
}

}  // namespace chromocap::garment
