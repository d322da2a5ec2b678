// The 26-DOF hand model of §6.1.1: skeleton, anatomical joint limits, forward kinematics
// and the rigid-segment glove mesh with its twenty patches (patch_layout.h).
//
// Sides. The thesis' glove is a left hand (Figure 3-7) and so is HandSide::kLeft, the default.
// HandSide::kRight is its mirror image through the hand frame's YZ plane (x -> -x): the thumb
// sits at -X instead of +X, the frame stays right-handed (+X = Y x Z) and every finger DOF keeps
// its meaning (flexion still curls toward the palm, positive abduction still spreads a finger
// away from the middle finger, positive thumb CMC abduction is still palmar). For the same
// finger angles the right hand's joints are the left hand's with x negated in the hand frame,
// and each patch covers the mirrored part of the hand (patch names keep meaning too).
//
// Kinematics. Every finger is a chain of three rigid bones hanging off the palm:
//   base joint  R_abd(about the bone's dorsal axis z) * R_flex(about its lateral axis -x)
//   middle      R_flex,  distal  R_flex
// Abduction is applied first, about the palm normal, so it spreads the fingers in the palm plane
// whatever the flexion; flexion then curls the (abducted) finger toward the palm (-z). For the
// four fingers positive abduction spreads a finger away from the middle finger (the middle finger
// itself: toward the thumb). The thumb's chain starts at the CMC joint with a rest frame that is
// splayed 35 degrees from +Y in the palm plane and pronated 60 degrees about its own axis, so that
// CMC "flexion" sweeps it across the palm toward the little finger and positive CMC "abduction"
// lifts it out of the palm plane in front of the palm (palmar abduction); together they oppose it.
//
// Bones (mesh.h): bone 0 is the palm (its frame is the hand frame); finger f has bones
// fingerBone(f, 0..2): proximal, middle, distal phalanx (thumb: metacarpal, proximal, distal).
// The joint at the root of bone fingerBone(f, s) is joint 1 + 4f + s; the fingertip is 1 + 4f + 3.
#pragma once

#include "chromocap/mesh.h"
#include "chromocap/types.h"

#include <Eigen/Geometry>

#include <array>

namespace chromocap {

// Rest geometry of one finger chain, in the hand frame, millimetres.
struct FingerChain {
  Vec3f base = Vec3f::Zero();            // base joint (MCP; thumb CMC)
  Mat3f restFrame = Mat3f::Identity();   // columns x (lateral), y (along the bone), z (dorsal)
  std::array<float, 3> length{};         // bone lengths; the distal one ends at the fingertip
  std::array<float, 4> radius{};         // glove radius at base, middle, distal joint and tip
  float abductionSign = 1.0f;            // maps the abduction DOF onto a rotation about +z
};

const char* toString(HandSide side);  // "left", "right"

class HandModel {
 public:
  // A hand of the given length (wrist crease to the middle fingertip, mm; §6.1.1 calibrates
  // 170..290). All proportions scale with it; 190 mm is a typical adult.
  static HandModel create(float handLengthMm = 190.0f, HandSide side = HandSide::kLeft);

  float handLengthMm() const { return handLength_; }
  HandSide side() const { return side_; }
  const FingerChain& finger(int f) const { return fingers_[static_cast<std::size_t>(f)]; }
  const Mesh& mesh() const { return mesh_; }  // rest pose (all angles zero) in the hand frame

  // Anatomical limits in radians; the six global DOFs are unbounded (+-infinity).
  const std::array<float, kDofCount>& lowerLimits() const { return lower_; }
  const std::array<float, kDofCount>& upperLimits() const { return upper_; }
  HandPose clampToLimits(const HandPose& q) const;
  bool withinLimits(const HandPose& q, float toleranceRad = 1e-5f) const;

  // Open flat hand, palm facing the camera, fingers up in the image, wrist at (0, 0, 600) mm.
  static HandPose neutralPose();

  // Camera-frame transform of every bone for pose q (bone frame -> camera frame). The palm
  // bone's frame is the hand frame; a phalanx's frame has its origin at its root joint.
  // Allocation-free.
  void boneTransforms(const HandPose& q, std::array<Eigen::Isometry3f, kBoneCount>& out) const;
  // The 21 joints of types.h in camera coordinates. Allocation-free.
  void forwardKinematics(const HandPose& q, Joints3& out) const;
  // Posed vertices and unit normals in camera coordinates. `out` is resized only when its sizes
  // differ from the mesh, so a reused PosedMesh never allocates.
  void pose(const HandPose& q, PosedMesh& out) const;

 private:
  HandModel() = default;
  void chainTransforms(const Eigen::Isometry3f& root, const HandPose& q, int f,
                       Eigen::Isometry3f* bones) const;

  float handLength_ = 190.0f;
  HandSide side_ = HandSide::kLeft;
  std::array<FingerChain, kFingerCount> fingers_{};
  std::array<float, kDofCount> lower_{};
  std::array<float, kDofCount> upper_{};
  std::array<Eigen::Isometry3f, kBoneCount> restInverse_{};  // hand frame -> bone frame at rest
  Mesh mesh_;
};

}  // namespace chromocap
