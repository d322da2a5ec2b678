#include "chromocap/body_model.h"

#include "body/body_mesh.h"
#include "chromocap/pose_math.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace chromocap {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

Eigen::Matrix3f rx(float a) { return Eigen::AngleAxisf(a, Vec3f::UnitX()).toRotationMatrix(); }
Eigen::Matrix3f ry(float a) { return Eigen::AngleAxisf(a, Vec3f::UnitY()).toRotationMatrix(); }
Eigen::Matrix3f rz(float a) { return Eigen::AngleAxisf(a, Vec3f::UnitZ()).toRotationMatrix(); }

Eigen::Isometry3f frame(const Vec3f& offset, const Eigen::Matrix3f& r) {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translation() = offset;
  t.linear() = r;
  return t;
}

}  // namespace

const std::array<const char*, kBodyJointCount> kBodyJointNames = {
    "Pelvis", "Waist", "Neck", "HeadTop", "RightShoulder", "RightElbow", "RightWrist",
    "LeftShoulder", "LeftElbow", "LeftWrist"};
const std::array<int, kBodyJointCount> kBodyJointParent = {-1, 0, 1, 2, 1, 4, 5, 1, 7, 8};

Status BodyShape::validate() const {
  if (!(armLengthMm >= 400.0f && armLengthMm <= 800.0f))
    return Status::error("BodyShape.armLengthMm must be 400..800 mm (got " +
                         std::to_string(armLengthMm) + ")");
  if (!(shoulderWidthMm >= 280.0f && shoulderWidthMm <= 520.0f))
    return Status::error("BodyShape.shoulderWidthMm must be 280..520 mm (got " +
                         std::to_string(shoulderWidthMm) + ")");
  return Status::ok();
}

Result<BodyModel> BodyModel::create(const BodyShape& shape) {
  if (Status s = shape.validate(); !s) return s;
  BodyModel m;
  m.shape_ = shape;
  m.upperArm_ = 0.54f * shape.armLengthMm;
  m.forearm_ = 0.46f * shape.armLengthMm;
  m.waistY_ = 220.0f;
  m.neckY_ = 300.0f;
  m.shoulderY_ = 265.0f;

  const float inf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < 6; ++i) m.lower_[static_cast<std::size_t>(i)] = -inf, m.upper_[static_cast<std::size_t>(i)] = inf;
  const auto limit = [&](int dof, float lo, float hi) {
    m.lower_[static_cast<std::size_t>(dof)] = lo * kDeg;
    m.upper_[static_cast<std::size_t>(dof)] = hi * kDeg;
  };
  limit(body_dof::kSpineFlex, -20, 45);
  limit(body_dof::kSpineLateral, -30, 30);
  limit(body_dof::kSpineTwist, -45, 45);
  limit(body_dof::kNeckFlex, -40, 50);
  limit(body_dof::kNeckTurn, -70, 70);
  for (int a = 0; a < 2; ++a) {
    limit(body_dof::arm(a, body_dof::kShoulderFlex), -50, 170);
    limit(body_dof::arm(a, body_dof::kShoulderAbduction), -20, 175);
    limit(body_dof::arm(a, body_dof::kShoulderTwist), -80, 80);
    limit(body_dof::arm(a, body_dof::kElbow), 0, 150);
  }

  body::BodyDimensions d;
  d.waistY = m.waistY_;
  d.neckY = m.neckY_;
  d.shoulderY = m.shoulderY_;
  d.shoulderHalfWidth = 0.5f * shape.shoulderWidthMm;
  d.upperArm = m.upperArm_;
  d.forearm = m.forearm_;
  Mesh local = body::buildLocalBodyMesh(d);
  m.local_ = local.vertices;
  m.localNormal_ = local.normals;
  // The rest mesh in the body frame (root at the origin, zero articulation).
  std::array<Eigen::Isometry3f, kBodyBoneCount> rest;
  m.boneTransforms(BodyPose::Zero(), rest);
  m.mesh_ = std::move(local);
  for (std::size_t v = 0; v < m.mesh_.vertices.size(); ++v) {
    const Eigen::Isometry3f& t = rest[m.mesh_.vertexBone[v]];
    m.mesh_.vertices[v] = t * m.local_[v];
    m.mesh_.normals[v] = t.linear() * m.localNormal_[v];
  }
  return m;
}

BodyPose BodyModel::clampToLimits(const BodyPose& q) const {
  BodyPose out = q;
  for (int i = 6; i < kDofCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out[i] = std::min(std::max(out[i], lower_[k]), upper_[k]);
  }
  return out;
}

BodyPose BodyModel::neutralPose() {
  BodyPose q = BodyPose::Zero();
  q.head<3>() = Vec3f(0.0f, 350.0f, 3000.0f);
  q[dof::kRx] = std::numbers::pi_v<float>;
  return q;
}

void BodyModel::boneTransforms(const BodyPose& q,
                               std::array<Eigen::Isometry3f, kBodyBoneCount>& out) const {
  using namespace body_dof;
  out[body_bone::kHips] = frame(q.head<3>(), poseRotation(q).toRotationMatrix());
  const Eigen::Isometry3f& hips = out[body_bone::kHips];
  out[body_bone::kChest] =
      hips * frame(Vec3f(0, waistY_, 0), rz(q[kSpineLateral]) * rx(q[kSpineFlex]) * ry(q[kSpineTwist]));
  const Eigen::Isometry3f& chest = out[body_bone::kChest];
  out[body_bone::kHead] = chest * frame(Vec3f(0, neckY_, 0), ry(q[kNeckTurn]) * rx(q[kNeckFlex]));
  for (int a = 0; a < 2; ++a) {
    const float side = a == 0 ? -1.0f : 1.0f;  // the right arm is on -X
    const Eigen::Matrix3f shoulder = rz(side * q[arm(a, kShoulderAbduction)]) *
                                     rx(-q[arm(a, kShoulderFlex)]) *
                                     ry(-side * q[arm(a, kShoulderTwist)]);
    out[static_cast<std::size_t>(body_bone::upperArm(a))] =
        chest * frame(Vec3f(side * 0.5f * shape_.shoulderWidthMm, shoulderY_, 0), shoulder);
    out[static_cast<std::size_t>(body_bone::forearm(a))] =
        out[static_cast<std::size_t>(body_bone::upperArm(a))] *
        frame(Vec3f(0, -upperArm_, 0), rx(-q[arm(a, kElbow)]));
  }
}

void BodyModel::forwardKinematics(const BodyPose& q, BodyJoints3& out) const {
  std::array<Eigen::Isometry3f, kBodyBoneCount> b;
  boneTransforms(q, b);
  out[0] = b[body_bone::kHips].translation();
  out[1] = b[body_bone::kChest].translation();
  out[2] = b[body_bone::kHead].translation();
  out[3] = b[body_bone::kHead] * Vec3f(0, 235.0f, 0);
  for (int a = 0; a < 2; ++a) {
    const auto s = static_cast<std::size_t>(4 + 3 * a);
    out[s] = b[static_cast<std::size_t>(body_bone::upperArm(a))].translation();
    out[s + 1] = b[static_cast<std::size_t>(body_bone::forearm(a))].translation();
    out[s + 2] = b[static_cast<std::size_t>(body_bone::forearm(a))] * Vec3f(0, -forearm_, 0);
  }
}

void BodyModel::pose(const BodyPose& q, PosedMesh& out) const {
  if (out.vertices.size() != local_.size()) out.vertices.resize(local_.size());
  if (out.normals.size() != local_.size()) out.normals.resize(local_.size());
  std::array<Eigen::Isometry3f, kBodyBoneCount> b;
  boneTransforms(q, b);
  for (std::size_t v = 0; v < local_.size(); ++v) {
    const Eigen::Isometry3f& t = b[mesh_.vertexBone[v]];
    out.vertices[v] = t * local_[v];
    out.normals[v] = t.linear() * localNormal_[v];
  }
}

}  // namespace chromocap
