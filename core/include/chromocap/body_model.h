// The upper-body model of ch. 6 (§6.1.2): a kinematic tree of hips, chest, head and two arms
// of two bones each, parameterised by arm length and shoulder width (the thesis swaps in "a
// scaled mesh (parameterized by arm length and shoulder width)" at the refinement step), with
// a closed tube mesh wearing the twenty shirt patches of body_layout.h.
//
// Pose. A body pose uses the same 26-float vector as the hand (types.h), so the database's
// pose records, blendPoses (Eq. 4.1) and the tracker's placeInCamera serve both garments:
//   q[0..2]  pelvis position in camera (or stage) coordinates, mm
//   q[3..5]  rotation vector taking body-frame vectors to camera frame
//   q[6..18] the 13 articulations of body_dof below, radians; q[19..25] unused, always 0.
// The body frame: origin at the pelvis, +X toward the subject's left, +Y up, +Z forward (the
// way the chest faces). Facing the camera upright is a rotation of pi about X.
//
// Kinematics (bone frames in parentheses; each child hangs off its parent):
//   hips (0)       = root
//   chest (1)      = hips  * T(0, waist, 0)    * Rz(lateral) * Rx(flex) * Ry(twist)
//   head (2)       = chest * T(0, neck, 0)     * Ry(turn) * Rx(flex)
//   upper arm (3|5)= chest * T(-+w/2, sh, 0)   * Rz(-+abduction) * Rx(-flex) * Ry(+-twist)
//   forearm (4|6)  = upper * T(0, -upper, 0)   * Rx(-elbow)
// (right arm first sign, left second.) At zero the arms hang straight down; shoulder flexion
// raises an arm forward, abduction sideways (a jumping jack is abduction to ~170 degrees),
// elbow flexion bends the forearm forward.
#pragma once

#include "chromocap/mesh.h"
#include "chromocap/status.h"
#include "chromocap/types.h"

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace chromocap {

using BodyPose = HandPose;  // the shared 26-float layout above

namespace body_dof {
inline constexpr int kSpineFlex = 6, kSpineLateral = 7, kSpineTwist = 8;
inline constexpr int kNeckFlex = 9, kNeckTurn = 10;
// Arm a (0 right, 1 left): shoulder flexion, abduction, twist, elbow flexion.
constexpr int arm(int a, int j) { return 11 + 4 * a + j; }
inline constexpr int kShoulderFlex = 0, kShoulderAbduction = 1, kShoulderTwist = 2, kElbow = 3;
inline constexpr int kUsed = 19;  // q[kUsed..25] are unused
}  // namespace body_dof

inline constexpr int kBodyBoneCount = 7;
namespace body_bone {
inline constexpr int kHips = 0, kChest = 1, kHead = 2;
constexpr int upperArm(int a) { return 3 + 2 * a; }
constexpr int forearm(int a) { return 4 + 2 * a; }
}  // namespace body_bone

// Output skeleton: 0 pelvis, 1 waist, 2 neck, 3 head top, then per arm a (0 right, 1 left)
// 4 + 3a + {0 shoulder, 1 elbow, 2 wrist}.
inline constexpr int kBodyJointCount = 10;
using BodyJoints3 = std::array<Vec3f, kBodyJointCount>;
using BodyJoints2 = std::array<Vec2f, kBodyJointCount>;
extern const std::array<const char*, kBodyJointCount> kBodyJointNames;
// Parent of each joint in the skeleton (-1 for the pelvis).
extern const std::array<int, kBodyJointCount> kBodyJointParent;

struct BodyShape {
  float armLengthMm = 560.0f;      // shoulder joint to wrist joint (upper arm 54%, forearm 46%)
  float shoulderWidthMm = 380.0f;  // between the two shoulder joints
  Status validate() const;         // arm 400..800, shoulders 280..520; names the field
};

class BodyModel {
 public:
  static Result<BodyModel> create(const BodyShape& shape = {});

  const BodyShape& shape() const { return shape_; }
  float upperArmMm() const { return upperArm_; }
  float forearmMm() const { return forearm_; }
  const Mesh& mesh() const { return mesh_; }  // rest pose (zero articulation) in the body frame
  // Each vertex in its bone's frame (for IK: posed = boneTransform[vertexBone] * local).
  const std::vector<Vec3f>& localVertices() const { return local_; }

  // Limits in radians; global DOFs +-infinity, unused slots [0, 0].
  const std::array<float, kDofCount>& lowerLimits() const { return lower_; }
  const std::array<float, kDofCount>& upperLimits() const { return upper_; }
  BodyPose clampToLimits(const BodyPose& q) const;

  // Upright, facing the camera, arms hanging, pelvis at (0, 350, 3000) mm.
  static BodyPose neutralPose();

  // Bone frame -> camera frame for every bone. Allocation-free.
  void boneTransforms(const BodyPose& q, std::array<Eigen::Isometry3f, kBodyBoneCount>& out) const;
  void forwardKinematics(const BodyPose& q, BodyJoints3& out) const;  // allocation-free
  // `out` is resized only when its sizes differ from the mesh.
  void pose(const BodyPose& q, PosedMesh& out) const;

 private:
  BodyModel() = default;

  BodyShape shape_;
  float upperArm_ = 0, forearm_ = 0;
  float waistY_ = 0, neckY_ = 0, shoulderY_ = 0;
  std::array<float, kDofCount> lower_{}, upper_{};
  std::vector<Vec3f> local_, localNormal_;
  Mesh mesh_;
};

}  // namespace chromocap
