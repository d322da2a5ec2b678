// The covariances R, Q and P of the §4.3 / §4.3.1 energy
//   q* = argmin sum_i ||f_i(q) - c_i||^2_R + ||q - q_p||^2_Q + ||q - q_h||^2_P,
// how they are learned from a training sequence (§4.3: "about local averages"; §5.3.4: about
// ground truth when there is one), their default values, and their versioned text form.
//
// Pose differences q - q' live in the solver's tangent space (ik_kinematics.h): translation in
// mm, the minimal rotation log(R R'^T) as a camera-frame rotation vector (radians; never the
// difference of two rotation vectors, which jumps where they wrap at pi), finger angles in
// radians. Q and P are covariances of such 26-vectors.
#pragma once

#include "chromocap/ik_constraint.h"
#include "chromocap/status.h"
#include "chromocap/types.h"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace chromocap {

using PoseCovariance = Eigen::Matrix<double, kDofCount, kDofCount>;

struct IkCovariances {
  Eigen::Matrix2d constraint = Eigen::Matrix2d::Identity();  // R: px^2, one weight-1 constraint
  PoseCovariance prior = PoseCovariance::Identity();         // Q: about the blended prior q_p
  PoseCovariance temporal = PoseCovariance::Identity();      // P: about the previous pose q_h
};

// Symmetric (to 1e-9 relative) and positive definite, every entry finite; names the field.
Status validateIkCovariances(const IkCovariances& c);

// Hand-set values for a tracker without a learned file (docs/IK.md says where they come from):
// R 3 px per coordinate; Q 15 mm across and 40 mm along the optical axis, 0.15 rad, 0.25 rad
// per finger angle; P 10 mm, 0.1 rad, 0.15 rad. All diagonal.
IkCovariances defaultIkCovariances();

// The inverses the solvers weigh with (§4.3): R^-1, Q^-1 and P^-1, the last two symmetrised
// (the inverse of a symmetric matrix is symmetric only to rounding). `c` must be valid.
struct IkInformation {
  Eigen::Matrix2d constraint = Eigen::Matrix2d::Identity();
  PoseCovariance prior = PoseCovariance::Identity();
  PoseCovariance temporal = PoseCovariance::Identity();
};
IkInformation ikInformation(const IkCovariances& c);

// --- Learning (§4.3, §5.3.4) ---------------------------------------------------------------

// Variance floors: no learned term ever gets an unbounded weight, however consistent the
// training data (a static training hand would otherwise make P^-1 enormous).
struct IkLearningOptions {
  double constraintFloorPx2 = 0.25;       // R diagonal >= (0.5 px)^2
  double translationFloorMm2 = 1.0;       // Q, P translation diagonal >= (1 mm)^2
  double rotationFloorRad2 = 7.6e-5;      // ... rotation >= (0.5 deg)^2
  double fingerFloorRad2 = 3.05e-4;       // ... finger angles >= (1 deg)^2
  // Q and P: (1 - s) * sample + s * diag(sample). A 26x26 covariance has 351 free entries and
  // a training sequence a few hundred frames, so the raw sample matrix is noisy off the
  // diagonal and can be near singular; shrinking toward its diagonal keeps it well conditioned
  // and positive definite while keeping the strong correlations (e.g. wrist depth vs the
  // crop's size error).
  double shrinkage = 0.3;                 // s in [0, 1]
  int minFrames = 10;                     // fewer frames for a term: an error naming it
};

struct IkTrainingFrame {
  HandPose prior;                          // q_p: the blended, placed prior of that frame
  std::optional<HandPose> previous;        // q_h, or none (the first frame after a loss)
  std::span<const IkConstraint> constraints;  // vertex ids and observed centroids c_i
  HandPose reference;                      // ground truth, or ikReferencePoses() of estimates
};

class HandModel;
struct CameraIntrinsics;

// R = mean over constraints of w (c - f(q_ref))(c - f(q_ref))^T (c = the constraint's target()), Q = mean (q_p - q_ref)(...)^T,
// P = mean (q_h - q_ref)(...)^T over frames with a q_h; all about zero (the thesis' sums, not
// about the sample mean), then shrinkage and floors. Errors name the term with too few samples
// or a vertex id outside the mesh.
Result<IkCovariances> learnIkCovariances(std::span<const IkTrainingFrame> frames,
                                         const HandModel& model, const CameraIntrinsics& camera,
                                         const IkLearningOptions& options = {});

// The §4.3 reference for recordings without ground truth: for each frame the average of the
// estimates in the window {-2, ..., 2} around it (truncated at the ends of the sequence):
// translation and angles linearly, rotations by the hemisphere-aligned quaternion mean
// (blendPoses), so poses on either side of the rotation-vector wrap average correctly.
// `out` must hold as many poses as `estimates` and must not overlap it. No allocation.
void ikReferencePoses(std::span<const HandPose> estimates, std::span<HandPose> out);

// --- Text format, version 1 ----------------------------------------------------------------
//   chromocap-ik-covariances 1
//   constraint <rxx> <rxy> <ryy>
//   prior <row> <26 numbers>        (rows 0..25, each once)
//   temporal <row> <26 numbers>     (rows 0..25, each once)
// '#' starts a comment; blank lines are ignored. The matrices must come out symmetric and
// positive definite. Errors name the source, the line and the field.
Result<IkCovariances> parseIkCovariances(std::string_view text, std::string_view sourceName);
// Shortest round-trip digits: parsing the output gives back the same doubles.
std::string formatIkCovariances(const IkCovariances& c);

}  // namespace chromocap
