// Shared helpers of the colour-stage tests: a colour model of the test palette, glove-like
// patch maps and frames rendered from them under an illuminant.
#pragma once

#include "chromocap/colour_model.h"
#include "chromocap/garment.h"
#include "chromocap/image.h"
#include "chromocap/types.h"

#include "../vision/vision_test_util.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace chromocap::testing {

// The palette as a model: one Gaussian per colour with per-channel sigma `sigma` plus the LUT
// quantisation variance, as fitColourModel would fit it from pixels of that noise.
inline ColourModel paletteModel(float sigma) {
  ColourModel model;
  for (int k = 0; k < kColourCount; ++k) {
    const auto& c = kTestPalette[static_cast<std::size_t>(k)];
    model.colours[static_cast<std::size_t>(k)] = {
        Vec3f(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])),
        Mat3f::Identity() * (sigma * sigma + kColourQuantisationVariance)};
  }
  return model;
}

// A glove-like patch map of side about 2s: a palm of 2 x 3 patches (1..6) in the square of
// side s centred at (cx, cy), four fingers of three patches each above it (7..18), a thumb of
// two patches to the left (19, 20). A one-pixel gap separates neighbouring patches.
inline void drawPatchHand(Image<std::uint8_t>& img, int cx, int cy, int s) {
  const int x0 = cx - s / 2, y0 = cy - s / 2;
  for (int q = 0; q < 6; ++q) {
    const int col = q % 2, row = q / 2;
    fillRect(img, x0 + col * s / 2, y0 + row * s / 3, x0 + (col + 1) * s / 2 - 1,
             y0 + (row + 1) * s / 3 - 1, static_cast<std::uint8_t>(1 + q));
  }
  for (int f = 0; f < 4; ++f) {
    const int fx0 = x0 + f * s / 4 + s / 32, fx1 = fx0 + s / 6;
    for (int j = 0; j < 3; ++j) {
      const int fy1 = y0 - 1 - j * (s / 4), fy0 = fy1 - s / 4 + 1;
      fillRect(img, fx0, fy0, fx1, fy1, static_cast<std::uint8_t>(7 + 3 * f + j));
    }
  }
  for (int j = 0; j < 2; ++j) {
    fillRect(img, x0 - (j + 1) * s / 4, y0 + s / 3, x0 - j * s / 4 - 1, y0 + s / 3 + s / 5,
             static_cast<std::uint8_t>(19 + j));
  }
}

// Renders a patch map as a camera frame: pixel = cast * mu_colour(patch) + N(0, noise), or
// `background` where the patch is 0. The camera sees cast * true colour, so W = cast^-1.
inline void renderFrame(const Image<std::uint8_t>& patches, const Garment& garment,
                        const ColourModel& model, const Mat3f& cast, float noise,
                        const std::array<std::uint8_t, 3>& background, std::uint32_t seed,
                        RgbImage& out) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, noise);
  for (int y = 0; y < patches.height(); ++y) {
    for (int x = 0; x < patches.width(); ++x) {
      const std::uint8_t p = patches.at(x, y);
      std::uint8_t* px = out.pixel(x, y);
      if (p == 0 || p > kPatchCount) {
        for (int ch = 0; ch < 3; ++ch) px[ch] = background[static_cast<std::size_t>(ch)];
        continue;
      }
      const int colour = garment.patchColour[p - 1u];
      const Vec3f v = cast * model.colours[static_cast<std::size_t>(colour - 1)].mean;
      for (int ch = 0; ch < 3; ++ch) {
        px[ch] = static_cast<std::uint8_t>(std::clamp(std::lround(v[ch] + n(rng)), 0l, 255l));
      }
    }
  }
}

}  // namespace chromocap::testing
