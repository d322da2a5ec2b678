// The prior's covariance for one frame from the neighbours it was blended from (§4.1.4 Eq. 4.1
// and §4.3's Q).
//
// The blended prior q_p is the mean of a mixture: k database poses q_i with the Eq. 4.1 weights
// w_i, each one as far from the truth as the prior's learned or hand-set covariance Q says. A
// single Gaussian with that mixture's first two moments has the covariance
//   Q_frame = Q + S,  S = sum_i w_i (q_i (-) q_p)(q_i (-) q_p)^T,
// the neighbours' spread about their blend, in the IK's tangent space (ik_kinematics.h). Where
// the neighbours agree, S is small and the prior holds as firmly as Q says: the fingers hidden
// in a fist keep the curl every neighbour agrees on. Where they disagree (the orientation of a
// fist, whose silhouette looks alike under many rotations), S loosens the prior along exactly
// those directions, and the constraints and the temporal term (§4.3.1) decide them instead of
// an average of unlike neighbours.
//
// The neighbours are the database's poses (hand at the reference placement); the prior is them
// blended and then placed in the camera (place_in_camera.h), which rotates every neighbour
// alike. The rotation block of S is therefore turned by that placement, and S carries no
// translation (the placement sets the translation from the crop, not from the neighbours).
#pragma once

#include "chromocap/ik_covariances.h"
#include "chromocap/types.h"

#include <span>

namespace chromocap {

// S about `blend` (the neighbours' Eq. 4.1 blend, database frame), its rotation block expressed
// in the frame of `placed` (the same blend placed in the camera): rotation and finger rows and
// columns, the translation ones zero. `weights` need not sum to one (they are normalised); no
// poses or a zero weight sum give zero. Allocation-free.
PoseCovariance neighbourSpread(std::span<const HandPose> poses, std::span<const float> weights,
                               const HandPose& blend, const HandPose& placed);

// (base + gain * spread)^-1, symmetrised: the prior information of one frame. `base` is Q
// (positive definite), `spread` positive semi-definite, gain >= 0, so the sum is positive
// definite. Allocation-free.
PoseCovariance priorInformation(const PoseCovariance& base, const PoseCovariance& spread, double gain);

}  // namespace chromocap
