// Shared fixtures of the IK tests: the model, cameras, random poses within the joint limits,
// chosen vertices and error measures.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/hand_model.h"
#include "chromocap/ik_constraint.h"
#include "chromocap/ik_kinematics.h"
#include "chromocap/pose_math.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace chromocap::iktest {

inline constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

inline CameraIntrinsics pinholeCamera() { return CameraIntrinsics{}; }

inline CameraIntrinsics distortedCamera() {
  CameraIntrinsics c;
  c.distortion = {-0.28, 0.09, 0.0012, -0.0009, -0.012};
  return c;
}

inline float uniform(std::mt19937& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

// A random rotation as a quaternion (uniform on SO(3)).
inline Eigen::Quaternionf randomRotation(std::mt19937& rng) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  return Eigen::Quaternionf(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// Finger angles uniform in the inner 80% of every joint range.
inline void randomFingers(const HandModel& m, std::mt19937& rng, HandPose& q) {
  for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const float lo = m.lowerLimits()[k], hi = m.upperLimits()[k], pad = 0.1f * (hi - lo);
    q[i] = uniform(rng, lo + pad, hi - pad);
  }
}

// A random pose in front of the camera: any rotation, wrist within +-60 mm of the axis.
inline HandPose randomPose(const HandModel& m, std::mt19937& rng) {
  HandPose q = HandPose::Zero();
  q[dof::kTx] = uniform(rng, -60.0f, 60.0f);
  q[dof::kTy] = uniform(rng, -40.0f, 40.0f);
  q[dof::kTz] = uniform(rng, 450.0f, 700.0f);
  setPoseRotation(q, randomRotation(rng));
  randomFingers(m, rng, q);
  return q;
}

// A hand seen from the palm side, slightly turned, fingers mildly curled: every bone in view.
inline HandPose frontalPose(const HandModel& m, std::mt19937& rng) {
  HandPose q = HandModel::neutralPose();
  q[dof::kTx] = uniform(rng, -30.0f, 30.0f);
  q[dof::kTy] = uniform(rng, 40.0f, 80.0f);
  q[dof::kTz] = uniform(rng, 450.0f, 550.0f);
  const Eigen::Quaternionf tilt(Eigen::AngleAxisf(uniform(rng, -0.3f, 0.3f), Vec3f::UnitX()) *
                                Eigen::AngleAxisf(uniform(rng, -0.3f, 0.3f), Vec3f::UnitY()));
  setPoseRotation(q, tilt * poseRotation(q));
  for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const float lo = m.lowerLimits()[k], hi = m.upperLimits()[k];
    q[i] = lo + (hi - lo) * uniform(rng, 0.25f, 0.5f);
  }
  return m.clampToLimits(q);
}

// Fingers +-15 deg, rotation up to 10 deg about a random axis, translation +-20 mm.
inline HandPose perturb(const HandModel& m, const HandPose& q, std::mt19937& rng) {
  HandPose p = q;
  for (int i = 0; i < 3; ++i) p[i] += uniform(rng, -20.0f, 20.0f);
  std::normal_distribution<float> n(0.0f, 1.0f);
  const Vec3f axis = Vec3f(n(rng), n(rng), n(rng)).normalized();
  setPoseRotation(p, Eigen::Quaternionf(Eigen::AngleAxisf(10.0f * kDeg, axis)) * poseRotation(q));
  for (int i = dof::kFirstFinger; i < kDofCount; ++i) p[i] += uniform(rng, -15.0f, 15.0f) * kDeg;
  return m.clampToLimits(p);
}

// `perBone` vertices on every bone, spread through its vertex list (the mesh generates a bone's
// vertices ring by ring along it, so these spread along the bone and around it).
inline std::vector<int> verticesOnEveryBone(const HandModel& m, int perBone) {
  const Mesh& mesh = m.mesh();
  std::vector<int> out;
  for (int b = 0; b < kBoneCount; ++b) {
    std::vector<int> onBone;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
      if (mesh.vertexBone[v] == b) onBone.push_back(static_cast<int>(v));
    for (int k = 0; k < perBone; ++k) {
      const std::size_t i = (onBone.size() * static_cast<std::size_t>(2 * k + 1)) /
                            static_cast<std::size_t>(2 * perBone);
      out.push_back(onBone[i]);
    }
  }
  return out;
}

// `perBone` vertices drawn at random from every bone.
inline std::vector<int> randomVerticesOnEveryBone(const HandModel& m, int perBone, std::mt19937& rng) {
  const Mesh& mesh = m.mesh();
  std::vector<int> out;
  for (int b = 0; b < kBoneCount; ++b) {
    std::vector<int> onBone;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
      if (mesh.vertexBone[v] == b) onBone.push_back(static_cast<int>(v));
    std::uniform_int_distribution<std::size_t> pick(0, onBone.size() - 1);
    for (int k = 0; k < perBone; ++k) out.push_back(onBone[pick(rng)]);
  }
  return out;
}

// Constraints that put `vertices` exactly where `truth` projects them (weight 1).
inline std::vector<IkConstraint> syntheticConstraints(const HandModel& m, const CameraIntrinsics& cam,
                                                      const HandPose& truth,
                                                      const std::vector<int>& vertices) {
  IkKinematics k(m);
  k.setPose(truth);
  std::vector<IkConstraint> out;
  for (const int v : vertices) {
    IkConstraint c;
    c.vertex = v;
    c.observed = cam.project(k.vertex(v)).cast<float>();
    c.weight = 1.0f;
    out.push_back(c);
  }
  return out;
}

// Mean 3-D distance of the 21 joints, mm.
inline double jointErrorMm(const HandModel& m, const HandPose& a, const HandPose& b) {
  Joints3 ja, jb;
  m.forwardKinematics(a, ja);
  m.forwardKinematics(b, jb);
  double sum = 0.0;
  for (int j = 0; j < kJointCount; ++j)
    sum += (ja[static_cast<std::size_t>(j)] - jb[static_cast<std::size_t>(j)]).norm();
  return sum / kJointCount;
}

// Root mean square reprojection error of the constraints at q, px.
inline double rmsPx(const HandModel& m, const CameraIntrinsics& cam, const HandPose& q,
                    const std::vector<IkConstraint>& cs) {
  IkKinematics k(m);
  k.setPose(q);
  double sum = 0.0;
  for (const IkConstraint& c : cs)
    sum += (cam.project(k.vertex(c.vertex)) - c.observed.cast<double>()).squaredNorm();
  return std::sqrt(sum / static_cast<double>(cs.size()));
}

}  // namespace chromocap::iktest
