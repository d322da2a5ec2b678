// §4.1: the database renders every entry with the hand's centre on the optical axis at the
// reference depth, so the blended estimate carries articulation and orientation only; this
// puts it where the crop says the hand is.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/lookup.h"
#include "chromocap/mean_shift_crop.h"

#include <Eigen/Geometry>

namespace chromocap::tracking {

// A query crop of half-size h sees the hand's centre at about referenceDepth * h0 / h, where
// h0 is the entry's crop half-size; the wrist sits wristDepthOffset behind that, on the ray
// through its pixel. The entry's orientation is relative to a hand seen along the optical
// axis, so it is turned by the rotation that takes the optical axis onto the ray through the
// crop centre.
//
// handScale is the tracked hand model's length over the database's. The tiny images are
// scale-normalised, so a database rendered for one hand serves any size for the articulation
// and orientation; only the placement scales: a hand k times larger seen at the same image
// size is k times farther, so both depths above are multiplied by k (§6.1.1's automatic hand
// size tracks one database with twelve model sizes).
// The turn placeInCamera gives an entry's orientation: the optical axis onto the ray through
// the crop's centre (applied on the left, camera frame).
Eigen::Quaternionf cropRayRotation(const Crop& crop, const CameraIntrinsics& camera);

HandPose placeInCamera(const BlendedEstimate& blended, const Crop& crop,
                       const CameraIntrinsics& camera, float referenceDepthMm,
                       float handScale = 1.0f);

}  // namespace chromocap::tracking
