// The printed hue chart of §3.1 and its measured model: 36 fully saturated HSV hues, 10 degrees
// apart, printed as a 6 x 6 grid and photographed; each hue is modelled by one Gaussian in
// normalised RGB, the space §3.1 selects colours in.
//
// A chart model comes either from a simulated measurement (simulateChartModel: the printed
// albedo seen through tools/sim's image formation under one illuminant) or from photographs
// with marked patches (fitChartModel on the pixels of each patch).
#pragma once

#include "chromocap/colour_model.h"
#include "chromocap/status.h"
#include "chromocap/types.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace chromocap::garment {

inline constexpr int kChartHues = 36;  // §3.1: 36 hues, uniformly distributed

// The nominal printed colour of hue `index` of a chart of `hueCount` hues: HSV(360 index /
// hueCount, 1, 1) as 8-bit sRGB.
RgbSample chartHueSrgb(int index, int hueCount = kChartHues);
double chartHueDegrees(int index, int hueCount = kChartHues);

// One measured hue: a Gaussian over normalised RGB (r, g) = (R, G) / (R + G + B); b is
// 1 - r - g, so two coordinates carry all of it.
struct ChromaGaussian {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
};

struct ChartModel {
  std::string source;               // how it was measured, e.g. "simulated tungsten"
  std::vector<ChromaGaussian> hues;  // hue i at [i]
};

// Fits a chart model from the pixels of each hue's patch (perHue[i]: hue i). Each hue needs at
// least kMinColourSamples pixels that are not black (R + G + B > 0). Errors name the hue.
Result<ChartModel> fitChartModel(std::span<const std::vector<RgbSample>> perHue,
                                 std::string source);

// Illuminants of the simulated measurement: a key light plus an ambient term of another
// colour (mixed lighting: a lamp and a window), both in linear RGB. The camera white-balances
// on the chart's paper under the key light, so the ambient tint is what shading leaves.
struct ChartIlluminant {
  std::string name;
  Vec3f key{1, 1, 1};
  Vec3f ambient{0.25f, 0.25f, 0.25f};
};
// daylight (white key, slightly blue sky ambient), tungsten (2850 K key, daylight ambient),
// led (cool 5000 K LED key, warm room ambient).
std::span<const ChartIlluminant> chartIlluminants();
Result<ChartIlluminant> findChartIlluminant(std::string_view name);

struct ChartSimulation {
  int views = 24;             // photographs of the sheet at different angles (Figure 3-2)
  int pixelsPerPatch = 400;   // pixels sampled per patch and view
  float noiseSigma = 2.0f;    // as sim::SimulationConfig
  float shotNoise = 0.02f;
  // The print: ink reflectance spans [inkFloor, paperWhite] of the nominal linear colour
  // (a printer cannot print pure primaries on paper that reflects 85%).
  float paperWhite = 0.85f;
  float inkFloor = 0.04f;
  std::uint64_t seed = 31;
  int hueCount = kChartHues;

  Status validate() const;  // names the first bad field
};

// The chart photographed `views` times under `illuminant`: view k sees the key light at
// incidence cos in [0.25, 1] (the sheet tilted), the image is formed as in tools/sim
// (albedo * irradiance in linear light, white balance, sRGB encoding, read + shot noise,
// rounding and clipping), and each hue's pixels are fitted by fitChartModel.
Result<ChartModel> simulateChartModel(const ChartIlluminant& illuminant,
                                      const ChartSimulation& simulation);

}  // namespace chromocap::garment
