// Gaussian colour model of the ten glove colours (§4.1.2, §5.2, §5.3.1).
//
// One Gaussian per colour in RGB, 0..255 units. The thesis trains a three-component mixture
// per colour; we keep one component, which the Mahalanobis-threshold classifier of §5.3.1
// (ColourClassifier) uses directly. The model is set-up data: parsed from a versioned text
// file or fitted from labelled ("scribbled", §5.2) samples; it is never touched per frame.
#pragma once

#include "chromocap/status.h"
#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace chromocap {

struct ColourGaussian {
  Vec3f mean = Vec3f::Zero();
  Mat3f covariance = Mat3f::Identity();
};

// colours[c] models colour id c + 1.
struct ColourModel {
  std::array<ColourGaussian, kColourCount> colours{};
};

using RgbSample = std::array<std::uint8_t, 3>;

// The minimum number of samples fitColourModel accepts per colour.
inline constexpr int kMinColourSamples = 10;

// Text format, version 1 (one colour per line, '#' starts a comment, blank lines ignored):
//   chromocap-colour-model 1
//   colour <id 1..10> mean <r> <g> <b> covariance <rr> <rg> <rb> <gg> <gb> <bb>
// Every colour id appears exactly once; covariances must be symmetric positive definite (the
// six numbers are its upper triangle). Errors name the source, the line and the field.
Result<ColourModel> parseColourModel(std::string_view text, std::string_view sourceName);
// Writes the format above with enough digits that parsing returns the same floats.
std::string formatColourModel(const ColourModel& model);

// Fits one Gaussian per colour: samples[c] holds RGB pixels labelled colour c + 1 and must
// have kColourCount entries of at least kMinColourSamples pixels each. The fitted covariance
// is the sample covariance plus kColourQuantisationVariance on the diagonal: the classifier
// looks pixels up by their LUT bin (colour_classifier.h), so it sees each pixel
// displaced by up to half a bin, a uniform error of variance binWidth^2/12 per channel; adding it
// keeps the threshold T meaning what it says and keeps a flat patch's covariance invertible.
inline constexpr int kColourLutBits = 5;                       // 32 bins per channel
inline constexpr int kColourLutBinWidth = 256 >> kColourLutBits;  // 8 levels per bin
inline constexpr float kColourQuantisationVariance =
    static_cast<float>(kColourLutBinWidth * kColourLutBinWidth) / 12.0f;
Result<ColourModel> fitColourModel(std::span<const std::vector<RgbSample>> samples);

// Checks a model before use: finite numbers, symmetric positive definite covariances.
Status validateColourGaussian(const ColourGaussian& gaussian);
Status validateColourModel(const ColourModel& model);

}  // namespace chromocap
