// Anatomical proportions of the hand model, as fractions of the hand length L (wrist crease to
// the middle fingertip). Sources: average adult proportions (palm length ~0.56 L, middle finger
// ~0.44 L, phalanx ratios ~1 : 0.6 : 0.5), finger widths ~17-18 mm at the base tapering to
// ~14 mm at the tip for L = 190 mm (§6.1.1 hand sizes 170..290 mm scale all of it).
#pragma once

#include "chromocap/hand_model.h"

#include <array>

namespace chromocap::hand {

// The palm slab: a lofted superellipsoid spanning y in [yMin, yMax] (hand frame), whose
// cross-section at height y is a rounded rectangle centred at x = centreX(y) with half-width
// halfWidth(y) and half-thickness halfThickness(y) (linear between the wrist and knuckle ends).
struct PalmShape {
  float yMin = 0, yMax = 0;
  float centreXWrist = 0, centreXKnuckles = 0;
  float halfWidthWrist = 0, halfWidthKnuckles = 0;
  float halfThicknessWrist = 0, halfThicknessKnuckles = 0;
  float halfThicknessMiddle = 0;
};

// Patch boundaries on the palm slab (patch_layout.h), hand frame.
struct PalmPatchSplit {
  float wristBandY = 0;  // y below this: wrist band
  float rowY = 0;        // y at or above this: knuckle row
  float columnX = 0;     // x at or above this: radial column
};

std::array<FingerChain, kFingerCount> makeFingerChains(float handLength);
PalmShape makePalmShape(float handLength);
PalmPatchSplit makePalmPatchSplit(float handLength);
void makeJointLimits(std::array<float, kDofCount>& lower, std::array<float, kDofCount>& upper);

}  // namespace chromocap::hand
