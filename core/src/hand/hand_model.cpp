#include "chromocap/hand_model.h"

#include "chromocap/pose_math.h"
#include "hand/glove_mesh.h"
#include "hand/skeleton.h"

#include <algorithm>
#include <cassert>
#include <numbers>
#include <utility>

namespace chromocap {
namespace {

Eigen::Isometry3f rootTransform(const HandPose& q) {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translation() = q.segment<3>(dof::kTx);
  t.linear() = poseRotation(q).toRotationMatrix();
  return t;
}

// The mirror through the hand frame's YZ plane, M = diag(-1, 1, 1). A chain of rotations R and
// offsets b mirrors to M R M and M b; flexion (about x) is unchanged by it and abduction (about
// z) changes sign, so the mirrored chain takes the same angles (hand_model.h, Sides).
Mat3f mirrored(const Mat3f& r) {
  const Mat3f m = Vec3f(-1.0f, 1.0f, 1.0f).asDiagonal();
  return m * r * m;
}

void mirrorChains(std::array<FingerChain, kFingerCount>& chains) {
  for (FingerChain& c : chains) {
    c.base.x() = -c.base.x();
    c.restFrame = mirrored(c.restFrame);
    c.abductionSign = -c.abductionSign;
  }
}

// Vertices and normals mirrored, triangles wound the other way so that they stay
// counter-clockwise seen from outside.
void mirrorMesh(Mesh& mesh) {
  for (Vec3f& v : mesh.vertices) v.x() = -v.x();
  for (Vec3f& n : mesh.normals) n.x() = -n.x();
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

// Flexion is positive toward the palm (-z), i.e. a rotation about -x.
Eigen::Matrix3f flexion(float angle) {
  return Eigen::AngleAxisf(-angle, Vec3f::UnitX()).toRotationMatrix();
}

}  // namespace

const char* toString(HandSide side) { return side == HandSide::kRight ? "right" : "left"; }

HandModel HandModel::create(float handLengthMm, HandSide side) {
  assert(handLengthMm > 0.0f);
  HandModel m;
  m.handLength_ = handLengthMm;
  m.side_ = side;
  m.fingers_ = hand::makeFingerChains(handLengthMm);
  hand::makeJointLimits(m.lower_, m.upper_);

  // Rest transforms in the hand frame: the pose with identity root and all angles zero. The
  // mesh is built on the left hand's skeleton and mirrored with it, so both sides share one
  // mesh builder and differ by exactly the mirror.
  HandPose rest = HandPose::Zero();
  std::array<Eigen::Isometry3f, kBoneCount> restBones;
  m.boneTransforms(rest, restBones);
  m.mesh_ = hand::buildGloveMesh(handLengthMm, m.fingers_, restBones);
  if (side == HandSide::kRight) {
    mirrorChains(m.fingers_);
    mirrorMesh(m.mesh_);
    m.boneTransforms(rest, restBones);
  }
  for (int b = 0; b < kBoneCount; ++b) {
    m.restInverse_[static_cast<std::size_t>(b)] = restBones[static_cast<std::size_t>(b)].inverse();
  }
  return m;
}

HandPose HandModel::clampToLimits(const HandPose& q) const {
  HandPose out = q;
  for (int i = 0; i < kDofCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out[i] = std::clamp(q[i], lower_[k], upper_[k]);
  }
  return out;
}

bool HandModel::withinLimits(const HandPose& q, float toleranceRad) const {
  for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!(q[i] >= lower_[k] - toleranceRad && q[i] <= upper_[k] + toleranceRad)) return false;
  }
  return true;
}

HandPose HandModel::neutralPose() {
  HandPose q = HandPose::Zero();
  q[dof::kTz] = 600.0f;
  // Hand +Z (dorsal) along camera +Z (away from the camera, so the palm faces it) and hand +Y
  // (fingers) along camera -Y (up in the image): a half turn about the optical axis.
  q[dof::kRz] = std::numbers::pi_v<float>;
  return q;
}

void HandModel::chainTransforms(const Eigen::Isometry3f& root, const HandPose& q, int f,
                                Eigen::Isometry3f* bones) const {
  const FingerChain& c = fingers_[static_cast<std::size_t>(f)];
  const float abduction = c.abductionSign * q[dof::finger(f, 1)];
  Eigen::Isometry3f base = Eigen::Isometry3f::Identity();
  base.translation() = c.base;
  base.linear() = c.restFrame * Eigen::AngleAxisf(abduction, Vec3f::UnitZ()).toRotationMatrix() *
                  flexion(q[dof::finger(f, 0)]);
  bones[0] = root * base;
  for (int s = 1; s < 3; ++s) {
    Eigen::Isometry3f joint = Eigen::Isometry3f::Identity();
    joint.translation() = Vec3f(0.0f, c.length[static_cast<std::size_t>(s - 1)], 0.0f);
    joint.linear() = flexion(q[dof::finger(f, s + 1)]);
    bones[s] = bones[s - 1] * joint;
  }
}

void HandModel::boneTransforms(const HandPose& q,
                               std::array<Eigen::Isometry3f, kBoneCount>& out) const {
  const Eigen::Isometry3f root = rootTransform(q);
  out[kPalmBone] = root;
  for (int f = 0; f < kFingerCount; ++f) {
    chainTransforms(root, q, f, &out[static_cast<std::size_t>(fingerBone(f, 0))]);
  }
}

void HandModel::forwardKinematics(const HandPose& q, Joints3& out) const {
  std::array<Eigen::Isometry3f, kBoneCount> bones;
  boneTransforms(q, bones);
  out[0] = bones[kPalmBone].translation();
  for (int f = 0; f < kFingerCount; ++f) {
    const auto j = static_cast<std::size_t>(1 + 4 * f);
    for (int s = 0; s < 3; ++s) {
      out[j + static_cast<std::size_t>(s)] =
          bones[static_cast<std::size_t>(fingerBone(f, s))].translation();
    }
    const float distal = fingers_[static_cast<std::size_t>(f)].length[2];
    out[j + 3] = bones[static_cast<std::size_t>(fingerBone(f, 2))] * Vec3f(0.0f, distal, 0.0f);
  }
}

void HandModel::pose(const HandPose& q, PosedMesh& out) const {
  if (out.vertices.size() != mesh_.vertices.size()) out.vertices.resize(mesh_.vertices.size());
  if (out.normals.size() != mesh_.normals.size()) out.normals.resize(mesh_.normals.size());
  std::array<Eigen::Isometry3f, kBoneCount> skin;
  boneTransforms(q, skin);
  for (int b = 0; b < kBoneCount; ++b) {
    const auto k = static_cast<std::size_t>(b);
    skin[k] = skin[k] * restInverse_[k];
  }
  for (std::size_t v = 0; v < mesh_.vertices.size(); ++v) {
    const Eigen::Isometry3f& t = skin[mesh_.vertexBone[v]];
    out.vertices[v] = t * mesh_.vertices[v];
    out.normals[v] = t.linear() * mesh_.normals[v];
  }
}

}  // namespace chromocap
