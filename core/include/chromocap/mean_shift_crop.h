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
  // The crop's box grows from the glove pixels of the converged (or seed) window across gaps
  // of at most max(minGapPixels, gapScale x that window's half-size) pixels: the seams
  // between patches and fingers, but not the space between the hand and an object beside it.
  float gapScale = 0.1f;
  int minGapPixels = 2;
  // seededCrop: the box never grows past seedReach times the seed's half-size from its centre.
  float seedReach = 3.0f;
};

// Checks settings before use (a config file is outside data): bandwidthScale in (0, 100],
// enclosureScale and seedReach in [1, 100], gapScale in [0, 1], minGapPixels in [1, 64],
// maxIterations >= 1, minPixels >= 1. The message names the field.
Status validateMeanShiftParams(const MeanShiftParams& params);

// §4.1.2: a uniform (square) kernel starts at the image centre with a window spanning the
// image; each iteration recentres on the mean of the glove pixels (id != kBackground) inside
// the window and sets the half-size to bandwidthScale standard deviations. It stops when the
// window's integer pixel bounds repeat (a fixed point) or after maxIterations.
//
// The thesis crops with the final mean and bandwidth; we need the crop to enclose the whole
// hand (a pointing finger reaches past any fixed number of standard deviations), so the crop
// is instead the bounding square of the glove pixels that are not isolated (at least one of
// their 8 neighbours is glove; larger speckle is denoiseIds' job) in the converged window,
// grown across small gaps (gapScale) to take in the rest of the hand, never past the
// converged window enlarged by enclosureScale. The square is centred on that bounding box;
// its side is the box's longer side. The same code normalises database renders and camera frames, so both get the same
// crop of the same hand.
//
// `params` must pass validateMeanShiftParams (asserted). Returns false, leaving `out` untouched, when the converged window holds fewer than
// minPixels glove pixels (or holds only isolated pixels). Deterministic: window statistics
// are integer sums; the few floating-point steps are IEEE-exact operations (add, multiply,
// divide, sqrt) with no contraction, so the result is bit-identical on x86 and ARM.
// No allocation; cost is one read per pixel of each window, the first being the image.
// `extent`, when given, receives the grown box itself (the hand's bounding rectangle, which
// the square crop centres on).
bool meanShiftCrop(ConstIdImageView colourIds, const MeanShiftParams& params, Crop& out,
                   ImageRegion* extent = nullptr);

// The crop from a window already known to hold the glove (§5.1's (x', y', s'), in the same
// coordinates as `colourIds`): the same box growth as meanShiftCrop, seeded by the glove
// pixels in the central half of `seed` (all of it when that holds none) and limited to
// seedReach x its half-size, without mean-shift, which a glove-coloured object near the hand
// would pull away (Figure 5-3's mousepad). False when no glove pixel is found or the grown box
// holds fewer than minPixels. Deterministic and allocation-free as meanShiftCrop.
bool seededCrop(ConstIdImageView colourIds, const Crop& seed, const MeanShiftParams& params, Crop& out,
                ImageRegion* extent = nullptr);

}  // namespace chromocap
