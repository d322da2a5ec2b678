// §4.3.1's temporal prior brought forward to the blend of Eq. 4.1 (§4.1.4): the k nearest
// neighbours re-weighted by how well each agrees with the previous frame's pose q_h before they
// are blended into the prior q_p of §4.3.
//
// Why: the §4.2 lookup ranks the neighbours by their tiny images alone. In a fist a neighbour
// whose rotation is flipped or 30° off can look as alike as the right one, and Eq. 4.1 then
// drags q_p toward it; the IK's temporal term P (§4.3.1) only pulls the *answer* toward q_h,
// and over ten frames the wrong prior wins (docs/RESULTS.md, issue 8, session 6).
//
// The weight: take each neighbour q_i as a sample of the truth q with the blend's error,
// q ~ N(q_i, Q) (§4.3's Q), and the temporal term's model of the motion, q ~ N(q_h, P)
// (§4.3.1's P). The evidence q_h then has likelihood N(q_i - q_h; 0, P + Q) under neighbour i,
// and Bayes' rule turns the Eq. 4.1 weight w_i into
//   w_i' ∝ w_i exp(-g/2 (q_i ⊖ q_h)ᵀ (P + Q)⁻¹ (q_i ⊖ q_h)),
// over the rotation and finger rows of the tangent space (ik_kinematics.h; a database entry has
// no translation: the tracker places it from the crop). g = 1 is that posterior; g < 1 tempers
// it (the neighbours are not independent samples, and P and Q are hand-set). Without q_h (the
// first frame, the first after a loss) the weights stay Eq. 4.1's.
#pragma once

#include "chromocap/ik_covariances.h"
#include "chromocap/types.h"

#include <Eigen/Core>

#include <span>

namespace chromocap {

// Rotation (3) and finger angles (20): the rows q_i ⊖ q_h is compared on.
inline constexpr int kTemporalBlendDofs = kDofCount - dof::kRx;
using TemporalBlendInformation = Eigen::Matrix<double, kTemporalBlendDofs, kTemporalBlendDofs>;

// (P + Q)⁻¹ of those rows: the inverse of the marginal covariance, i.e. of the rotation-and-
// finger block of P + Q (not the block of the full inverse). P and Q must be positive definite
// (validateIkCovariances).
TemporalBlendInformation temporalBlendInformation(const IkCovariances& covariances);

// Multiplies weights[i] by exp(-gain/2 d_i²), d_i² = (placed[i] ⊖ previous)ᵀ Λ (…) on the
// rotation and finger rows, and normalises them to sum 1. `placed` are the neighbours' poses
// with the rotation the tracker gives them in the camera (placeInCamera's turn onto the crop's
// ray); their translation is ignored. Computed in the log domain, so a tiny Eq. 4.1 weight or a
// large d² never makes the sum 0; weights that are all 0 are left alone. Uses
// min(placed.size(), weights.size(), kMaxNeighbours) entries. gain 0 leaves the weights as they are (only
// normalised). No allocation.
void reweightByPrevious(std::span<const HandPose> placed, const HandPose& previous,
                        const TemporalBlendInformation& information, double gain,
                        std::span<float> weights);

}  // namespace chromocap
