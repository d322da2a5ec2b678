// Locating the glove in a classified id map: mean-shift with a variable bandwidth (§4.1.2).
#pragma once

#include "chromocap/image.h"
#include "chromocap/status.h"
#include "chromocap/types.h"

namespace chromocap {

// A square region of an image: centre and half the side, in pixels. Pixel (x, y) covers
// [x - 0.5, x + 0.5] x [y - 0.5, y + 0.5], so a crop of half-size h spans 2h pixels.
struct Crop {
  float centreX = 0.0f;
  float centreY = 0.0f;
  float halfSize = 0.0f;
};

struct MeanShiftParams {
  // The next window's half-size is bandwidthScale times the larger of the x and y standard
  // deviations of the glove pixels in the current window. Above sqrt(3) a window that cuts a
  // uniform blob grows until it holds it; 2.5 also holds a palm with spread fingers.
  float bandwidthScale = 2.5f;
  int maxIterations = 20;
  // Fewer glove pixels than this in the converged window: no glove.
  int minPixels = 30;
  // The crop is the bounding square of the glove pixels within enclosureScale times
  // the converged half-size of the centre (see meanShiftCrop). Large enough for a pointing
  // finger, whose tip lies beyond 2.5 standard deviations; small enough to exclude a
  // distractor that mean-shift has already left behind.
  float enclosureScale = 1.6f;
};

// Checks settings before use (a config file is outside data): bandwidthScale in (0, 100],
// enclosureScale in [1, 100], maxIterations >= 1, minPixels >= 1. The message names the field.
Status validateMeanShiftParams(const MeanShiftParams& params);

// §4.1.2: a uniform (square) kernel starts at the image centre with a window spanning the
// image; each iteration recentres on the mean of the glove pixels (id != kBackground) inside
// the window and sets the half-size to bandwidthScale standard deviations. It stops when the
// window's integer pixel bounds repeat (a fixed point) or after maxIterations.
//
// The thesis crops with the final mean and bandwidth; we need the crop to enclose the whole
// hand (a pointing finger reaches past any fixed number of standard deviations), so the crop
// is instead the bounding square of the glove pixels that are not isolated (at least one of
// their 8 neighbours is glove; larger speckle is denoiseIds' job) inside the converged window
// enlarged by enclosureScale. The square is centred on that bounding box; its side is the box's longer
// side. The same code normalises database renders and camera frames, so both get the same
// crop of the same hand.
//
// `params` must pass validateMeanShiftParams (asserted). Returns false, leaving `out` untouched, when the converged window holds fewer than
// minPixels glove pixels (or holds only isolated pixels). Deterministic: window statistics
// are integer sums; the few floating-point steps are IEEE-exact operations (add, multiply,
// divide, sqrt) with no contraction, so the result is bit-identical on x86 and ARM.
// No allocation; cost is one read per pixel of each window, the first being the image.
bool meanShiftCrop(ConstIdImageView colourIds, const MeanShiftParams& params, Crop& out);

}  // namespace chromocap
