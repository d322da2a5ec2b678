// §4.1: the database renders every entry with the hand's centre on the optical axis at the
// reference depth, so the blended estimate carries articulation and orientation only; this
// puts it where the crop says the hand is.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/lookup.h"
#include "chromocap/mean_shift_crop.h"

namespace chromocap::tracking {

// A query crop of half-size h sees the hand's centre at about referenceDepth * h0 / h, where
// h0 is the entry's crop half-size; the wrist sits wristDepthOffset behind that, on the ray
// through its pixel. The entry's orientation is relative to a hand seen along the optical
// axis, so it is turned by the rotation that takes the optical axis onto the ray through the
// crop centre.
HandPose placeInCamera(const BlendedEstimate& blended, const Crop& crop,
                       const CameraIntrinsics& camera, float referenceDepthMm);

}  // namespace chromocap::tracking
