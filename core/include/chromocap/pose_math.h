// Rotation helpers on HandPose (types.h: q[3..5] is a rotation vector) and pose interpolation
// and blending (the weighted pose average of Eq. 4.1, §4.1.4). Everything is allocation-free.
#pragma once

#include "chromocap/types.h"

#include <Eigen/Geometry>

#include <span>

namespace chromocap {

// The rotation (hand frame -> camera frame) of q as a unit quaternion.
Eigen::Quaternionf poseRotation(const HandPose& q);
// Writes `r` into q[3..5] as a rotation vector of angle <= pi.
void setPoseRotation(HandPose& q, const Eigen::Quaternionf& r);

// t = 0 gives a, t = 1 gives b: linear in translation and joint angles, slerp (shortest arc)
// in rotation.
HandPose interpolatePoses(const HandPose& a, const HandPose& b, float t);

// Weighted mean: translation and joint angles are averaged linearly, rotations by the
// normalised weighted sum of quaternions, each flipped into the hemisphere of the first pose's
// quaternion (q and -q are the same rotation). Weights must be >= 0 with a positive sum and
// as many as poses; they need not sum to one. A convex combination, so joint angles stay
// within any box (e.g. joint limits) that holds all the inputs.
HandPose blendPoses(std::span<const HandPose> poses, std::span<const float> weights);

}  // namespace chromocap
